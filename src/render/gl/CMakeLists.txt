# flyer_gl: the headless OpenGL context (OSMesa, created in gl_context.cpp only, since Mesa 25.1
# drops OSMesa), GL 3.3 core declarations and shader helpers. Knows nothing of creatures.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Threads REQUIRED)

add_library(flyer_gl STATIC gl.cpp gl_context.cpp)
target_include_directories(flyer_gl PUBLIC ${PROJECT_SOURCE_DIR}/src)
# -lOSMesa only, never libGL: libglvnd's dispatch would win and glGetString would return NULL.
# PUBLIC: the renderer calls GL entry points that libOSMesa exports.
target_link_libraries(flyer_gl PUBLIC PkgConfig::OSMESA PRIVATE Threads::Threads)
target_compile_options(flyer_gl PRIVATE ${FLYER_WARNINGS})
