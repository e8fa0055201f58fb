# flyer_gl: the headless OpenGL context (OSMesa, created in gl_context.cpp only, since Mesa 25.1
# drops OSMesa), GL 3.3 core declarations and shader helpers. Knows nothing of creatures.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Threads REQUIRED)

add_library(flyer_gl STATIC gl.cpp gl_context.cpp)
target_include_directories(flyer_gl PUBLIC ${PROJECT_SOURCE_DIR}/src)
# OSMesa's headers only: gl_context.cpp loads libOSMesa (never libGL) when the first context is
# made, so that a program linking flyer_gl loads Mesa and LLVM only when it draws.
target_include_directories(flyer_gl SYSTEM PUBLIC ${OSMESA_INCLUDE_DIRS})
target_link_libraries(flyer_gl PRIVATE Threads::Threads ${CMAKE_DL_LIBS})
target_compile_options(flyer_gl PRIVATE ${FLYER_WARNINGS})
