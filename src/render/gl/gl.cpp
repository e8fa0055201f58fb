#include "render/gl/gl.h"

#include <stdexcept>
#include <vector>

namespace flyer::gl {
namespace {

GLuint compile(const char* name, GLenum type, const std::string& source) {
  const GLuint s = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint n = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &n);
    std::vector<char> log(std::max(1, n));
    glGetShaderInfoLog(s, n, nullptr, log.data());
    throw std::runtime_error(std::string("shader ") + name + ": " + log.data());
  }
  return s;
}

}  // namespace

GLuint make_program(const char* name, const std::string& vertex, const std::string& fragment) {
  const GLuint v = compile(name, GL_VERTEX_SHADER, vertex);
  const GLuint f = compile(name, GL_FRAGMENT_SHADER, fragment);
  const GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint n = 0;
    glGetProgramiv(p, GL_INFO_LOG_LENGTH, &n);
    std::vector<char> log(std::max(1, n));
    glGetProgramInfoLog(p, n, nullptr, log.data());
    throw std::runtime_error(std::string("program ") + name + ": " + log.data());
  }
  return p;
}

void check(const char* where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) {
    throw std::runtime_error(std::string("OpenGL error 0x") + std::to_string(e) + " in " + where);
  }
}

}  // namespace flyer::gl
