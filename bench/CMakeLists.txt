find_package(benchmark REQUIRED)

# Microseconds per simulation step: the full step against a bare ODE skeleton.
add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE flyer_sim PkgConfig::ODE benchmark::benchmark)
target_compile_options(bench_step PRIVATE ${FLYER_WARNINGS})
target_compile_definitions(bench_step PRIVATE FLYER_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

# Frames per second of the renderer alone and with H.264 encoding.
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE flyer_render flyer_gl)
target_compile_options(bench_render PRIVATE ${FLYER_WARNINGS})

# Evaluations per second on the thread pool and the GA's bookkeeping share.
add_executable(bench_evolve bench_evolve.cpp)
target_link_libraries(bench_evolve PRIVATE flyer_evolve)
target_compile_options(bench_evolve PRIVATE ${FLYER_WARNINGS})

if(FLYER_WITH_MPI)
  # The MPI evaluator's rate and the spread of evaluation times (bench/mpi_bench.sh).
  add_executable(bench_mpi bench_mpi.cpp)
  target_link_libraries(bench_mpi PRIVATE flyer_mpi)
  target_compile_options(bench_mpi PRIVATE ${FLYER_WARNINGS})
endif()

# The convergence study's probe (docs/RESULTS.md).
add_executable(probe_substeps probe_substeps.cpp)
target_link_libraries(probe_substeps PRIVATE flyer_sim)
target_compile_options(probe_substeps PRIVATE ${FLYER_WARNINGS})
add_executable(convergence_study convergence_study.cpp)
target_link_libraries(convergence_study PRIVATE flyer_evolve)
target_compile_options(convergence_study PRIVATE ${FLYER_WARNINGS})

# The cost of converged flights against the bare step (docs/PERFORMANCE.md).
add_executable(bench_substeps bench_substeps.cpp)
target_link_libraries(bench_substeps PRIVATE flyer_evolve)
target_compile_options(bench_substeps PRIVATE ${FLYER_WARNINGS})

# The movie features' cost: shadow on and off, the bare OSMesa floor, a 1080p montage.
add_executable(bench_movie bench_movie.cpp)
target_link_libraries(bench_movie PRIVATE flyer_render flyer_gl)
target_compile_options(bench_movie PRIVATE ${FLYER_WARNINGS})
