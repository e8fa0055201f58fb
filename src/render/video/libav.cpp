#include "render/video/libav.h"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace flyer {
namespace {

struct Library {
  const char* soname;
  void* handle = nullptr;
};

void* open_library(const char* soname) {
  void* handle = dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    throw std::runtime_error(std::string("cannot load ") + soname + " (" + dlerror() +
                             "): tools/bootstrap.sh installs FFmpeg's libraries");
  }
  return handle;
}

bool load() {
  // The sonames of the headers compiled against: their ABI.
  Library avutil{"libavutil.so." AV_STRINGIFY(LIBAVUTIL_VERSION_MAJOR)};
  Library avcodec{"libavcodec.so." AV_STRINGIFY(LIBAVCODEC_VERSION_MAJOR)};
  Library avformat{"libavformat.so." AV_STRINGIFY(LIBAVFORMAT_VERSION_MAJOR)};
  for (Library* l : {&avutil, &avcodec, &avformat}) l->handle = open_library(l->soname);
#define FLYER_LIBAV_LOAD(library, function)                                          \
  function = reinterpret_cast<decltype(function)>(dlsym(library.handle, #function)); \
  if (function == nullptr) {                                                         \
    throw std::runtime_error(std::string(library.soname) + " lacks " #function);     \
  }
  FLYER_LIBAV_FUNCTIONS(FLYER_LIBAV_LOAD)
#undef FLYER_LIBAV_LOAD
  return true;
}

}  // namespace

void load_libav() {
  static const bool loaded = load();  // a throw leaves it unloaded: the next call tries again
  (void)loaded;
}

}  // namespace flyer
