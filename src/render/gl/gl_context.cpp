#include "render/gl/gl_context.h"

#include <GL/osmesa.h>

#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace flyer {

GlContext::GlContext(int width, int height, int threads) {
  if (std::getenv("LP_NUM_THREADS") == nullptr) {
    const int n = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
    setenv("LP_NUM_THREADS", std::to_string(std::max(1, n)).c_str(), 1);
  }
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attributes, nullptr);
  if (ctx == nullptr) throw std::runtime_error("OSMesa: cannot create a core 3.3 context");
  context_ = ctx;
  buffer_.resize(static_cast<std::size_t>(width) * height * 4);
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(ctx);
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (r == nullptr || v == nullptr) {
    OSMesaDestroyContext(ctx);
    throw std::runtime_error("OSMesa: the context answers no GL_RENDERER (linked against libGL?)");
  }
  renderer_ = r;
  version_ = v;
}

GlContext::~GlContext() {
  if (context_ != nullptr) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

}  // namespace flyer
