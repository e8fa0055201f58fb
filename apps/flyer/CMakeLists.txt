add_executable(flyer
  main.cpp
  cli.cpp
  commands.cpp
  cmd_batch_render.cpp
  cmd_best.cpp
  cmd_coefficients.cpp
  cmd_converge.cpp
  cmd_disturb.cpp
  cmd_evolve.cpp
  cmd_export.cpp
  cmd_figures.cpp
  cmd_filmstrip.cpp
  cmd_lineup.cpp
  cmd_info.cpp
  cmd_power_curve.cpp
  cmd_render.cpp
  cmd_simulate.cpp
  cmd_strouhal.cpp
  cmd_table.cpp
  cmd_validate.cpp
  options.cpp
  progress.cpp
)
target_link_libraries(flyer PRIVATE flyer_jobs cxxopts::cxxopts)
target_compile_options(flyer PRIVATE ${FLYER_WARNINGS})
if(FLYER_WITH_MPI)
  target_link_libraries(flyer PRIVATE flyer_mpi)
endif()
