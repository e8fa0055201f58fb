// Consecutive images of a flight side by side with the wingtip trajectory drawn over them
// (the article's Figures 24-26), and line-ups of creatures to scale (Figure 16).
#pragma once

#include <string>
#include <vector>

#include "recording/recording.h"
#include "render/renderer.h"

namespace flyer {

struct FilmstripOptions {
  int every = 10;  ///< Recorded steps between panels.
  /// When positive, the seconds between panels instead of `every` (panels sampled at their
  /// exact times: `flyer filmstrip --playback X` gives X / fps, consecutive frames of the
  /// movie at that playback).
  double interval_s = 0.0;
  int count = 8;  ///< Panels.
  int start = 0;  ///< First recorded step.
  int panel_width = 320;
  int panel_height = 320;
  int columns = 0;  ///< Panels per row (0: all in one row).
  CameraMode camera = CameraMode::kSide;
  AntiAliasing aa = AntiAliasing::kMsaa;
  bool labels = true;  ///< "t = ... s" in each panel.
  /// Drawn as a translucent ghost in each panel at the same time (the undisturbed twin); not
  /// owned.
  const FlightRecording* ghost = nullptr;
  int threads = 0;
};

/// The recorded steps between panels, near `target_s` seconds, at which `count` panels of a
/// wingbeat of `cycle_period_s` show `count` different phases of it, spread as evenly as the
/// steps allow (at best 1/count of a beat apart). A fixed interval that is a whole number of
/// beats shows one pose `count` times, and half a beat only two. Searched within half to one
/// and a half times the target; `cycle_period_s` 0 (no wingbeat) gives the target.
int wingbeat_every(double cycle_period_s, double time_step_s, double target_s, int count);

/// The smallest gap between the wingbeat phases (in beats, 0 to 1/count) of `count` panels
/// `every` steps apart: how well a strip shows the beat.
double wingbeat_phase_spread(double cycle_period_s, double time_step_s, int every, int count);

/// The strip; throws InputError if the panels run past the recording.
Image render_filmstrip(const FlightRecording& r, const FilmstripOptions& o,
                       std::string* gl_renderer = nullptr);

struct LineupOptions {
  int width = 1600;
  int height = 600;
  AntiAliasing aa = AntiAliasing::kMsaa;
  int threads = 0;
};

/// Several creatures at their neutral pose, side by side to scale and labelled with their
/// name, species and span. `creatures` are one-frame recordings (neutral_recording).
Image render_lineup(const std::vector<FlightRecording>& creatures, const LineupOptions& o,
                    std::string* gl_renderer = nullptr);

/// Images one above the other (centred, white between), for multi-row figures.
Image stack_vertically(const std::vector<Image>& images, int gap = 6);

}  // namespace flyer
