# flyer_mpi: the MPI evaluator, behind the Evaluator interface of flyer_evolve (built when
# OpenMPI is found; tools/bootstrap.sh installs it).
add_library(flyer_mpi STATIC mpi_evaluator.cpp mpi_run.cpp)
target_include_directories(flyer_mpi PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flyer_mpi PUBLIC flyer_evolve MPI::MPI_CXX)
target_compile_options(flyer_mpi PRIVATE ${FLYER_WARNINGS})
target_compile_definitions(flyer_mpi PUBLIC FLYER_HAVE_MPI=1)
