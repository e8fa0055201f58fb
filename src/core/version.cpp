#include "core/version.h"

#include <string>

#include "core/git_describe.h"

namespace flyer {

const char* flyer_version() {
  return FLYER_VERSION;
}

const char* flyer_build_version() {
  static const std::string v =
      std::string(FLYER_VERSION) + (FLYER_GIT_DESCRIBE[0] ? " (git " FLYER_GIT_DESCRIBE ")" : "");
  return v.c_str();
}

}  // namespace flyer
