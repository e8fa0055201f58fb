# flyer_model: the creature description, genome and species files, aerodynamic formulas and
# flight recordings. No ODE, no GL, no libav: the renderer may use it.
add_library(flyer_model STATIC
  aero_coefficients.cpp
  aero_forces.cpp
  atomic_file.cpp
  controller.cpp
  development.cpp
  flight_summary.cpp
  genome_io.cpp
  geometry.cpp
  json_fields.cpp
  morphometrics.cpp
  power_curve.cpp
  recording_csv.cpp
  recording_io.cpp
  recording_start.cpp
  sim_options.cpp
  species.cpp
  substeps.cpp
  viability.cpp
)
target_include_directories(flyer_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flyer_model PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(flyer_model PRIVATE ${FLYER_WARNINGS})
target_compile_definitions(flyer_model PRIVATE
  FLYER_SOURCE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")

# flyer_sim: the ODE world and the stepping of flights.
add_library(flyer_sim STATIC
  flight.cpp
  flight_state.cpp
  ode_world.cpp
)
target_link_libraries(flyer_sim PUBLIC flyer_model PRIVATE PkgConfig::ODE)
target_compile_options(flyer_sim PRIVATE ${FLYER_WARNINGS})
