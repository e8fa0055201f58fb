# flyer_core: the basics every target uses: vectors and quaternions, errors, JSON fields,
# atomic files and their clean-up on Ctrl-C, hashing, ranges. No ODE, no GL, no libav.
add_library(flyer_core STATIC
  atomic_file.cpp
  csv.cpp
  format.cpp
  interrupt.cpp
  json_fields.cpp
  version.cpp
)
target_include_directories(flyer_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flyer_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(flyer_core PRIVATE ${FLYER_WARNINGS})
# `flyer --version` adds `git describe` when built from a checkout (cmake/git_describe.cmake).
set(FLYER_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(flyer_git_describe
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}
          -DOUT=${FLYER_GENERATED}/core/git_describe.h -P ${PROJECT_SOURCE_DIR}/cmake/git_describe.cmake
  BYPRODUCTS ${FLYER_GENERATED}/core/git_describe.h)
add_dependencies(flyer_core flyer_git_describe)
target_include_directories(flyer_core PRIVATE ${FLYER_GENERATED})
# Only version.cpp sees the definition, so a version change rebuilds one file.
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS FLYER_VERSION="${PROJECT_VERSION}")
