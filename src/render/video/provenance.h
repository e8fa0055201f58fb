// Reading back the provenance tags flyer writes into its movies and images, whatever the
// container: MP4/WebM metadata, PNG tEXt chunks, GIF comment extensions.
#pragma once

#include <filesystem>

#include "render/video/image.h"

namespace flyer {

/// Whether `path` names a file flyer tags (.mp4, .webm, .gif, .png; any case).
bool is_tagged_media(const std::filesystem::path& path);

/// The tags of such a file (those of other programs too). InputError when it cannot be read
/// or is not one.
Provenance read_provenance(const std::filesystem::path& path);

}  // namespace flyer
