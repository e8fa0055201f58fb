#include "render/gl/gl_context.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "render/gl/gl.h"

namespace flyer {
namespace {

// The soname of Debian 12's libosmesa6 (Mesa 22.3). Never libGL: libglvnd's dispatch would
// answer glGetString with NULL.
constexpr const char* kOsMesaLibrary = "libOSMesa.so.8";

/// The OSMesa entry points flyer calls, from libOSMesa loaded at run time: Mesa and LLVM cost
/// a command 40 ms to load, so only one that draws loads them.
struct OsMesa {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
};

OsMesa load_osmesa() {
  void* library = dlopen(kOsMesaLibrary, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    throw std::runtime_error(std::string("cannot load ") + kOsMesaLibrary + " (" + dlerror() +
                             "): tools/bootstrap.sh installs libosmesa6");
  }
  auto need = [&](const char* name) {
    void* f = dlsym(library, name);
    if (f == nullptr) throw std::runtime_error(std::string(kOsMesaLibrary) + " lacks " + name);
    return f;
  };
  OsMesa api;
  api.create_context_attribs =
      reinterpret_cast<decltype(api.create_context_attribs)>(need("OSMesaCreateContextAttribs"));
  api.make_current = reinterpret_cast<decltype(api.make_current)>(need("OSMesaMakeCurrent"));
  api.destroy_context =
      reinterpret_cast<decltype(api.destroy_context)>(need("OSMesaDestroyContext"));
  const auto get_proc_address =
      reinterpret_cast<decltype(&OSMesaGetProcAddress)>(need("OSMesaGetProcAddress"));
  // The GL pointers of gl.h; the same for every context (Mesa's dispatch finds the current one).
#define FLYER_GL_LOAD(Name, NAME)                                               \
  gl##Name = reinterpret_cast<PFNGL##NAME##PROC>(get_proc_address("gl" #Name)); \
  if (gl##Name == nullptr)                                                      \
    throw std::runtime_error(std::string(kOsMesaLibrary) + " lacks gl" #Name);
  FLYER_GL_FUNCTIONS(FLYER_GL_LOAD)
#undef FLYER_GL_LOAD
  return api;
}

/// Loaded once, by the first context of the process, on whichever thread makes it.
const OsMesa& osmesa() {
  static const OsMesa api = load_osmesa();
  return api;
}

}  // namespace

GlContext::GlContext(int width, int height, int threads) {
  // Before Mesa is loaded and its first context made: llvmpipe reads it then.
  if (std::getenv("LP_NUM_THREADS") == nullptr) {
    const int n = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
    setenv("LP_NUM_THREADS", std::to_string(std::max(1, n)).c_str(), 1);
  }
  const OsMesa& api = osmesa();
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
  OSMesaContext ctx = api.create_context_attribs(attributes, nullptr);
  if (ctx == nullptr) throw std::runtime_error("OSMesa: cannot create a core 3.3 context");
  context_ = ctx;
  buffer_.resize(static_cast<std::size_t>(width) * height * 4);
  if (!api.make_current(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    api.destroy_context(ctx);
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (r == nullptr || v == nullptr) {
    api.destroy_context(ctx);
    throw std::runtime_error("OSMesa: the context answers no GL_RENDERER (libGL loaded?)");
  }
  renderer_ = r;
  version_ = v;
}

GlContext::~GlContext() {
  if (context_ != nullptr) osmesa().destroy_context(static_cast<OSMesaContext>(context_));
}

}  // namespace flyer
