# flyer_render: scenes filled from flight recordings, cameras, overlays, the renderer, film strips
# and render jobs. Draws through flyer_gl and writes through flyer_video; it reads recordings
# (flyer_recording) and knows nothing of ODE or the evolution.
add_subdirectory(gl)
add_subdirectory(video)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(Threads REQUIRED)

add_library(flyer_render STATIC
  camera.cpp
  filmstrip.cpp
  font.cpp
  frame_writers.cpp
  montage.cpp
  movie_output.cpp
  render_job.cpp
  render_tags.cpp
  renderer.cpp
  scene.cpp
)
target_include_directories(flyer_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flyer_render PUBLIC flyer_recording flyer_video
  PRIVATE flyer_gl PkgConfig::STB Threads::Threads)
target_compile_options(flyer_render PRIVATE ${FLYER_WARNINGS})
