# flyer_evolve: fitness, the genetic algorithm, evaluators and checkpoints. Uses flyer_sim,
# never the renderer.
add_library(flyer_evolve STATIC
  best_creatures.cpp
  checkpoint.cpp
  convergence.cpp
  qualification.cpp
  evaluation.cpp
  evaluator.cpp
  evolution.cpp
  fitness.cpp
  genetics.cpp
  grid.cpp
  random.cpp
  run.cpp
  run_dir.cpp
  selection.cpp
  skeleton_census.cpp
  thread_pool_evaluator.cpp
)
target_include_directories(flyer_evolve PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flyer_evolve PUBLIC flyer_sim)
target_compile_options(flyer_evolve PRIVATE ${FLYER_WARNINGS})
find_package(Threads REQUIRED)
target_link_libraries(flyer_evolve PUBLIC Threads::Threads)
