// flyer disturb's job (SPEC section 11): one creature disturbed at each torque in turn, each
// run's recordings, profile, metrics, movie and film strip in a folder of its own, and a list
// of every run in the output folder.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/json_fields.h"
#include "experiments/disturbance.h"
#include "model/creature_model.h"
#include "render/render_job.h"

namespace flyer {

struct DisturbRequest {
  DisturbanceSpec base;         ///< Every run's impulse but its torque.
  std::vector<double> torques;  ///< N m; one run each, in order.
  std::filesystem::path out;    ///< Made when missing (its parent must exist); a rerun keeps it.
  bool render = true;           ///< A movie and a film strip of each run.
  /// The movies' size and options; the camera is the job's: chase for a roll, side for a pitch.
  RenderOptions movie;
  /// Called with a line as each run is flown; may be empty.
  std::function<void(const std::string&)> progress;
  /// Called with a warning about the movies (a wingbeat the frame rate cannot show); may be
  /// empty.
  std::function<void(const std::string&)> warning;
};

/// One run's metrics (disturbance.h's, with "creature" and "folder").
using DisturbRun = Json;

/// Flies and writes every run of `request` on `model`: OUT/AXIS_TNm/ with disturbed.rec,
/// undisturbed.rec, profile.csv, metrics.json and, when rendering, disturbed.mp4 (the
/// undisturbed twin a ghost) and sequence.png; then OUT/metrics.json, listing these runs and
/// those of an earlier call it did not fly again. `on_run` (may be empty) sees each run's
/// metrics as it is written. A folder it made is removed when it fails. Returns the runs.
std::vector<DisturbRun> disturb_job(const CreatureModel& model, const DisturbRequest& request,
                                    const std::function<void(const DisturbRun&)>& on_run = {});

}  // namespace flyer
