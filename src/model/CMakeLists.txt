# flyer_model: the immutable creature description: genome and species files, flight options,
# development, controllers, morphometrics, aerodynamic coefficients, the power curve and the
# sub-step rule. No ODE, no GL, no libav.
add_library(flyer_model STATIC
  aero_coefficients.cpp
  controller.cpp
  development.cpp
  genome_io.cpp
  geometry.cpp
  morphometrics.cpp
  power_curve.cpp
  sim_options.cpp
  species.cpp
  substeps.cpp
  viability.cpp
)
target_link_libraries(flyer_model PUBLIC flyer_core)
target_compile_options(flyer_model PRIVATE ${FLYER_WARNINGS})
target_compile_definitions(flyer_model PRIVATE
  FLYER_SOURCE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
