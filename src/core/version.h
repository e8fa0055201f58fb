// The program's version, as recorded in run configs, batch indexes and `flyer --version`.
#pragma once

namespace flyer {

/// The project version from CMake (e.g. "0.1.0").
const char* flyer_version();

}  // namespace flyer
