// OpenGL 3.3 core declarations (libOSMesa exports the entry points) and small helpers.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <string>

namespace flyer::gl {

/// Compiles and links a program from vertex and fragment sources; throws std::runtime_error
/// with the driver's log on failure.
GLuint make_program(const char* name, const std::string& vertex, const std::string& fragment);

/// Throws std::runtime_error naming `where` if glGetError reports an error.
void check(const char* where);

}  // namespace flyer::gl
