#include "core/version.h"

namespace flyer {

const char* flyer_version() {
  return FLYER_VERSION;
}

}  // namespace flyer
