// An offscreen OpenGL 3.3 core context. The only file that knows how the context is made
// (OSMesa today; an EGL backend can join here when Mesa drops OSMesa).
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace flyer {

/// A current OpenGL context with no window. Rendering goes into framebuffer objects; the
/// context's own buffer is only what OSMesa needs to make it current.
class GlContext {
 public:
  /// Creates a core-profile 3.3 context sized `width` x `height` and makes it current on this
  /// thread. Sets LP_NUM_THREADS (llvmpipe's rasterizer threads) to `threads` unless the
  /// environment already sets it. Throws std::runtime_error when no context can be made.
  GlContext(int width, int height, int threads = 0);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& renderer() const { return renderer_; }
  /// GL_VERSION.
  const std::string& version() const { return version_; }

 private:
  void* context_ = nullptr;
  std::vector<unsigned char> buffer_;
  std::string renderer_, version_;
};

}  // namespace flyer
