# flyer_experiments: disturbances, Strouhal numbers and creature tables (SPEC section 11).
add_library(flyer_experiments STATIC
  creature_table.cpp
  disturbance.cpp
  strouhal.cpp
)
target_include_directories(flyer_experiments PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flyer_experiments PUBLIC flyer_sim)
target_compile_options(flyer_experiments PRIVATE ${FLYER_WARNINGS})
