# flyer_export: recordings as files other programs read: NumPy archives (Python), glTF
# binaries (Blender, three.js) and the report viewer's flight data. No ODE, no GL, no libav.
add_library(flyer_export STATIC
  gltf.cpp
  npz_writer.cpp
  recording_npz.cpp
  viewer_data.cpp
)
target_include_directories(flyer_export PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flyer_export PUBLIC flyer_recording)
target_compile_options(flyer_export PRIVATE ${FLYER_WARNINGS})
