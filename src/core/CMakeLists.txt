# flyer_core: the basics every target uses: vectors and quaternions, errors, JSON fields,
# atomic files, hashing, ranges. No ODE, no GL, no libav.
add_library(flyer_core STATIC
  atomic_file.cpp
  csv.cpp
  format.cpp
  json_fields.cpp
  version.cpp
)
target_include_directories(flyer_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flyer_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(flyer_core PRIVATE ${FLYER_WARNINGS})
# Only version.cpp sees the definition, so a version change rebuilds one file.
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS FLYER_VERSION="${PROJECT_VERSION}")
