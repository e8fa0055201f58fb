# flyer_render: OSMesa context, scenes, cameras, overlays, PNG and MP4 writers. It reads flight
# recordings (flyer_model) and knows nothing of ODE or the evolution.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(Threads REQUIRED)

add_library(flyer_render STATIC
  camera.cpp
  filmstrip.cpp
  font.cpp
  gl.cpp
  gl_context.cpp
  mp4_writer.cpp
  png_writer.cpp
  render_job.cpp
  renderer.cpp
  scene.cpp
)
target_include_directories(flyer_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
# -lOSMesa only, never libGL: libglvnd's dispatch would win and glGetString would return NULL.
target_link_libraries(flyer_render PUBLIC flyer_recording
  PRIVATE PkgConfig::OSMESA PkgConfig::LIBAV PkgConfig::STB Threads::Threads)
target_compile_options(flyer_render PRIVATE ${FLYER_WARNINGS})
