#include "render/movie_output.h"

#include <malloc.h>
#include <unistd.h>

#include <cstdio>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/frame_writers.h"
#include "render/video/gif_writer.h"
#include "render/video/movie_writer.h"
#include "render/video/png_writer.h"

namespace flyer {

MovieOutput::MovieOutput(const std::filesystem::path& movie,
                         const std::filesystem::path& frames_dir, const RenderOptions& o,
                         const Provenance& tags)
    : movie_(movie), frames_dir_(frames_dir) {
  // llvmpipe allocates large per-frame bins; above glibc's default mmap threshold every frame
  // would map and zero fresh pages (measured: 5% of a 720p movie's time).
  mallopt(M_MMAP_THRESHOLD, 128 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  // PNG frames go to a temporary sibling folder, renamed into place when complete.
  if (!frames_dir.empty()) {
    std::error_code ec;
    if (std::filesystem::exists(frames_dir, ec) && !std::filesystem::is_empty(frames_dir, ec)) {
      throw InputError("--frames: " + frames_dir.string() + " is not empty");
    }
    frames_tmp_ = frames_dir.parent_path() /
                  ("." + frames_dir.filename().string() + ".tmp." + std::to_string(::getpid()));
    std::filesystem::remove_all(frames_tmp_, ec);
    std::filesystem::create_directories(frames_tmp_, ec);
    if (ec) {
      throw InputError("--frames: cannot create " + frames_dir.string() + ": " + ec.message());
    }
    frames_guard_ = InterruptGuard(frames_tmp_, true);
  }
  if (!movie.empty()) {
    MovieOptions m = o.mp4;
    m.fps = o.fps;
    if (movie_format(movie) == MovieFormat::kGif) {
      gif_ = std::make_unique<GifWriter>(movie, o.width, o.height, o.fps, tags);
    } else {
      writer_ = std::make_unique<MovieWriter>(movie, o.width, o.height, m, tags);
    }
  }
  FrameWriters::EncodeSink encode;
  if (writer_) encode = [this](const YuvImage& f) { writer_->add(f); };
  FrameWriters::PngSink png;
  if (!frames_tmp_.empty()) {
    png = [this, tags](const Image& f, int index) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", index);
      try {
        write_png(frames_tmp_ / name, f, tags);
      } catch (const InputError& e) {
        // The user knows the folder by the name it will have, not by its temporary one.
        std::string what = e.what();
        const std::string tmp = frames_tmp_.string();
        if (const auto at = what.find(tmp); at != std::string::npos)
          what.replace(at, tmp.size(), frames_dir_.string());
        throw InputError("--frames: " + what);
      }
    };
  }
  if (gif_) {
    // The GIF takes the RGBA frames on the PNG stage's thread, after the PNG (if any).
    png = [this, frames = std::move(png)](const Image& f, int index) {
      if (frames) frames(f, index);
      gif_->add(f);
    };
  }
  // Only the yuv converter takes GL's bottom-up rows as they are.
  bottom_up_ = frames_tmp_.empty() && !gif_;
  writers_ = std::make_unique<FrameWriters>(o.width, o.height, encode, png);
}

MovieOutput::~MovieOutput() {
  writers_.reset();  // joins the threads before the sinks they call go
  if (!frames_tmp_.empty() && !keep_frames_) {
    std::error_code ec;
    std::filesystem::remove_all(frames_tmp_, ec);
  }
}

bool MovieOutput::failed() const {
  return writers_->failed();
}

void MovieOutput::push(const std::shared_ptr<Image>& frame) {
  writers_->push(frame);
}

void MovieOutput::finish(RenderResult& result) {
  writers_->finish();
  if (writer_) writer_->finish();
  if (gif_) {
    const std::uintmax_t bytes = gif_->finish();
    if (bytes > kGifSizeCap) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "%s is %.1f MB, over the %.0f MB a slide or README takes well: lower --width "
                    "and --height, --seconds or --fps",
                    movie_.string().c_str(), bytes / 1e6, kGifSizeCap / 1e6);
      result.warnings.push_back(line);
    }
  }
  if (!frames_tmp_.empty()) {
    std::error_code ec;
    if (std::filesystem::exists(frames_dir_, ec)) std::filesystem::remove(frames_dir_, ec);
    std::filesystem::rename(frames_tmp_, frames_dir_, ec);
    if (ec) throw InputError("--frames: cannot move the frames into " + frames_dir_.string());
    keep_frames_ = true;
    frames_guard_.release();
    sync_directory(frames_dir_.parent_path());
  }
}

}  // namespace flyer
