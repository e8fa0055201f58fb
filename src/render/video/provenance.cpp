#include "render/video/provenance.h"

#include <cctype>
#include <string>

#include "core/error.h"
#include "render/video/gif_writer.h"
#include "render/video/movie_writer.h"
#include "render/video/png_writer.h"

namespace flyer {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

bool is_tagged_media(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".mp4" || ext == ".webm" || ext == ".gif" || ext == ".png";
}

Provenance read_provenance(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".png") return read_png_tags(path);
  if (ext == ".gif") return read_gif_tags(path);
  if (ext == ".mp4" || ext == ".webm") return read_movie_tags(path);
  throw InputError(path.string() + ": expected a .mp4, .webm, .gif or .png file");
}

}  // namespace flyer
