// OpenGL 3.3 core declarations and small helpers. The entry points are pointers that
// GlContext fills from libOSMesa, which it loads on first use (gl_context.cpp): a command that
// draws nothing does not load Mesa and LLVM.
#pragma once

#include <GL/glcorearb.h>  // types, constants and PFNGL...PROC; no prototypes

#include <string>

/// The GL functions flyer calls: X(Name, NAME) for glName, of type PFNGLNAMEPROC. A call to one
/// not listed here does not compile.
#define FLYER_GL_FUNCTIONS(X)                                       \
  X(ActiveTexture, ACTIVETEXTURE)                                   \
  X(AttachShader, ATTACHSHADER)                                     \
  X(BindBuffer, BINDBUFFER)                                         \
  X(BindFramebuffer, BINDFRAMEBUFFER)                               \
  X(BindRenderbuffer, BINDRENDERBUFFER)                             \
  X(BindTexture, BINDTEXTURE)                                       \
  X(BindVertexArray, BINDVERTEXARRAY)                               \
  X(BlendFunc, BLENDFUNC)                                           \
  X(BlitFramebuffer, BLITFRAMEBUFFER)                               \
  X(BufferData, BUFFERDATA)                                         \
  X(CheckFramebufferStatus, CHECKFRAMEBUFFERSTATUS)                 \
  X(Clear, CLEAR)                                                   \
  X(ClearColor, CLEARCOLOR)                                         \
  X(CompileShader, COMPILESHADER)                                   \
  X(CopyTexSubImage2D, COPYTEXSUBIMAGE2D)                           \
  X(CreateProgram, CREATEPROGRAM)                                   \
  X(CreateShader, CREATESHADER)                                     \
  X(DeleteShader, DELETESHADER)                                     \
  X(DepthFunc, DEPTHFUNC)                                           \
  X(DepthMask, DEPTHMASK)                                           \
  X(Disable, DISABLE)                                               \
  X(DrawArrays, DRAWARRAYS)                                         \
  X(DrawArraysInstanced, DRAWARRAYSINSTANCED)                       \
  X(Enable, ENABLE)                                                 \
  X(EnableVertexAttribArray, ENABLEVERTEXATTRIBARRAY)               \
  X(FramebufferRenderbuffer, FRAMEBUFFERRENDERBUFFER)               \
  X(FramebufferTexture2D, FRAMEBUFFERTEXTURE2D)                     \
  X(GenBuffers, GENBUFFERS)                                         \
  X(GenFramebuffers, GENFRAMEBUFFERS)                               \
  X(GenRenderbuffers, GENRENDERBUFFERS)                             \
  X(GenTextures, GENTEXTURES)                                       \
  X(GenVertexArrays, GENVERTEXARRAYS)                               \
  X(GetError, GETERROR)                                             \
  X(GetProgramInfoLog, GETPROGRAMINFOLOG)                           \
  X(GetProgramiv, GETPROGRAMIV)                                     \
  X(GetShaderInfoLog, GETSHADERINFOLOG)                             \
  X(GetShaderiv, GETSHADERIV)                                       \
  X(GetString, GETSTRING)                                           \
  X(GetUniformLocation, GETUNIFORMLOCATION)                         \
  X(LinkProgram, LINKPROGRAM)                                       \
  X(PixelStorei, PIXELSTOREI)                                       \
  X(PolygonOffset, POLYGONOFFSET)                                   \
  X(ReadPixels, READPIXELS)                                         \
  X(RenderbufferStorage, RENDERBUFFERSTORAGE)                       \
  X(RenderbufferStorageMultisample, RENDERBUFFERSTORAGEMULTISAMPLE) \
  X(Scissor, SCISSOR)                                               \
  X(ShaderSource, SHADERSOURCE)                                     \
  X(StencilFunc, STENCILFUNC)                                       \
  X(StencilOp, STENCILOP)                                           \
  X(TexImage2D, TEXIMAGE2D)                                         \
  X(TexParameteri, TEXPARAMETERI)                                   \
  X(Uniform1f, UNIFORM1F)                                           \
  X(Uniform1i, UNIFORM1I)                                           \
  X(Uniform2f, UNIFORM2F)                                           \
  X(Uniform2i, UNIFORM2I)                                           \
  X(Uniform3fv, UNIFORM3FV)                                         \
  X(UniformMatrix3fv, UNIFORMMATRIX3FV)                             \
  X(UniformMatrix4fv, UNIFORMMATRIX4FV)                             \
  X(UseProgram, USEPROGRAM)                                         \
  X(VertexAttribDivisor, VERTEXATTRIBDIVISOR)                       \
  X(VertexAttribPointer, VERTEXATTRIBPOINTER)                       \
  X(Viewport, VIEWPORT)

namespace flyer {

// glName, a pointer in namespace flyer (so that it cannot clash with libOSMesa's own symbol):
// null until the first GlContext is made.
#define FLYER_GL_DECLARE(Name, NAME) inline PFNGL##NAME##PROC gl##Name = nullptr;
FLYER_GL_FUNCTIONS(FLYER_GL_DECLARE)
#undef FLYER_GL_DECLARE

namespace gl {

/// Compiles and links a program from vertex and fragment sources; throws std::runtime_error
/// with the driver's log on failure.
GLuint make_program(const char* name, const std::string& vertex, const std::string& fragment);

/// Throws std::runtime_error naming `where` if glGetError reports an error.
void check(const char* where);

}  // namespace gl
}  // namespace flyer
