# The program: main.cpp dispatches to the commands of flyer_cli (one file each: parse the
# options, call one library function, print), which the options fuzz target links too.
add_library(flyer_cli STATIC
  cli.cpp
  commands.cpp
  examples.cpp
  cmd_batch_render.cpp
  cmd_best.cpp
  cmd_coefficients.cpp
  cmd_converge.cpp
  cmd_disturb.cpp
  cmd_evolve.cpp
  cmd_export.cpp
  cmd_figures.cpp
  cmd_report.cpp
  cmd_filmstrip.cpp
  cmd_lineup.cpp
  cmd_montage.cpp
  cmd_info.cpp
  cmd_power_curve.cpp
  cmd_qualify.cpp
  cmd_render.cpp
  cmd_simulate.cpp
  cmd_skeletons.cpp
  cmd_strouhal.cpp
  cmd_table.cpp
  cmd_validate.cpp
  options.cpp
  progress.cpp
)
target_include_directories(flyer_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flyer_cli PUBLIC flyer_jobs flyer_export PRIVATE cxxopts::cxxopts)
target_compile_options(flyer_cli PRIVATE ${FLYER_WARNINGS})
if(FLYER_WITH_MPI)
  target_link_libraries(flyer_cli PRIVATE flyer_mpi)
endif()
add_executable(flyer main.cpp)
target_link_libraries(flyer PRIVATE flyer_cli)
target_compile_options(flyer PRIVATE ${FLYER_WARNINGS})
