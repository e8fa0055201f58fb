// Several flights in one movie, tiled and time-synchronised (the top creatures of a species
// side by side): each tile its own camera, every tile at the same flight time.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "recording/recording.h"
#include "render/render_job.h"

namespace flyer {

struct MontageOptions {
  /// The whole movie's size, frame rate, playback, camera, anti-aliasing, trails and shadow;
  /// seconds 0 shows the longest flight whole (a shorter one stays at its last pose).
  RenderOptions render;
  int columns = 0, rows = 0;  ///< The grid; 0 and 0: the squarest that holds every flight.
};

/// The grid (columns, rows) for `n` flights: the options' when given (InputError when it holds
/// fewer than n tiles), else the squarest.
std::pair<int, int> montage_grid(int n, const MontageOptions& o);

/// Frames of the montage: the longest flight's seconds (or o.render.seconds) / playback x fps.
int montage_frames(const std::vector<FlightRecording>& flights, const MontageOptions& o);

/// Renders the montage to `movie` (.mp4, .webm or .gif). `labels` (one per flight) are drawn
/// in each tile with the time. Flights of different time steps are each sampled at the frame
/// times. InputError for no flights, a grid too small or labels that do not match.
RenderResult render_montage(const std::vector<FlightRecording>& flights,
                            const std::vector<std::string>& labels, const MontageOptions& o,
                            const std::filesystem::path& movie,
                            const RenderProgress& progress = nullptr);

}  // namespace flyer
