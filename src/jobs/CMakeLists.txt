# flyer_jobs: the long jobs that join runs, flights and pictures: batch renders, the article's
# figures and flyer disturb's runs. The only target that uses both the evolution and the
# renderer; each command of the program calls one function here or in a lower library.
add_library(flyer_jobs STATIC batch_render.cpp disturb_job.cpp figures.cpp index.cpp report.cpp
  table.cpp)
target_include_directories(flyer_jobs PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flyer_jobs PUBLIC flyer_evolve flyer_experiments flyer_render flyer_export)
target_compile_options(flyer_jobs PRIVATE ${FLYER_WARNINGS})
find_package(Threads REQUIRED)
target_link_libraries(flyer_jobs PRIVATE Threads::Threads)
# figures.cpp runs tools/figures.py from the source tree unless FLYER_TOOLS names another.
set_source_files_properties(figures.cpp PROPERTIES
  COMPILE_DEFINITIONS FLYER_SOURCE_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
