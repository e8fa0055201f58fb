find_package(benchmark REQUIRED)

# Microseconds per simulation step: the full step against a bare ODE skeleton.
add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE flyer_sim PkgConfig::ODE benchmark::benchmark)
target_compile_options(bench_step PRIVATE ${FLYER_WARNINGS})
target_compile_definitions(bench_step PRIVATE FLYER_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
