// The program's version, as recorded in run configs, batch indexes and `flyer --version`.
#pragma once

namespace flyer {

/// The project version from CMake (e.g. "0.1.0"): what run configs and render stamps record,
/// so that outputs do not change with every commit.
const char* flyer_version();

/// The version and, when built from a checkout, `git describe` of that build (e.g.
/// "0.1.0 (git 729a515-dirty)"): what `flyer --version` prints.
const char* flyer_build_version();

}  // namespace flyer
