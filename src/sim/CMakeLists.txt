# flyer_sim: the physics: the ODE world, aerodynamic forces and the stepping of flights. The
# only target that links ODE; it links neither GL nor libav.
add_library(flyer_sim STATIC
  aero_forces.cpp
  flight.cpp
  flight_state.cpp
  ode_world.cpp
)
target_link_libraries(flyer_sim PUBLIC flyer_recording PRIVATE PkgConfig::ODE)
target_compile_options(flyer_sim PRIVATE ${FLYER_WARNINGS})
