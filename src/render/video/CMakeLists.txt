# flyer_video: images to files: PNG (stb), MP4, WebM and GIF (libav). Knows nothing of GL or scenes.
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_library(flyer_video STATIC gif_writer.cpp libav.cpp movie_writer.cpp png_writer.cpp provenance.cpp yuv.cpp)
target_include_directories(flyer_video PUBLIC ${PROJECT_SOURCE_DIR}/src)
# libav's headers only: libav.cpp loads its libraries when a movie is first written or read.
target_include_directories(flyer_video SYSTEM PRIVATE ${LIBAV_INCLUDE_DIRS})
target_link_libraries(flyer_video PUBLIC flyer_core PRIVATE PkgConfig::STB ${CMAKE_DL_LIBS})
target_compile_options(flyer_video PRIVATE ${FLYER_WARNINGS})
