#include "sim/flight.h"

#include <algorithm>

#include "model/substeps.h"

namespace flyer {

void record_frame(const CreatureModel& model, const FlightState& s, FlightRecording& r) {
  auto push3 = [](std::vector<float>& out, const Vec3& v) {
    out.push_back(static_cast<float>(v.x()));
    out.push_back(static_cast<float>(v.y()));
    out.push_back(static_cast<float>(v.z()));
  };
  r.time.push_back(s.time());
  const Vec3 c = s.com(), v = s.com_velocity();
  r.com.insert(r.com.end(), {c.x(), c.y(), c.z()});
  r.com_velocity.insert(r.com_velocity.end(), {v.x(), v.y(), v.z()});
  for (int i = 0; i < s.body_count(); ++i) {
    const Pose p = s.body_pose(i);
    push3(r.poses, p.position);
    const Quat& q = p.orientation;
    r.poses.insert(r.poses.end(), {static_cast<float>(q.w()), static_cast<float>(q.x()),
                                   static_cast<float>(q.y()), static_cast<float>(q.z())});
  }
  for (const MembraneModel& m : model.membranes) {
    for (const BodyPoint& bp : m.vertices) push3(r.membranes, s.point(bp));
  }
  if (model.tail.present) {
    const Pose body = s.body_pose(0);
    for (const Vec3& t : model.tail.vertices) push3(r.tail, body.position + body.orientation * t);
  }
  for (double a : s.dof_angles()) r.dof_angles.push_back(static_cast<float>(a));
  for (double t : s.dof_torques()) r.dof_torques.push_back(static_cast<float>(t));
  for (const Vec3& f : s.aero_forces()) push3(r.aero_forces, f);
}

FlightTally::FlightTally(const CreatureModel& model, const FlightState& state)
    : flying_(state.body_count() > 0) {
  start_.v_mp_m_s = model.morphometrics.v_mp_m_s;
  start_.substeps = state.substeps();
  if (flying_) {
    start_.altitude_start_m = state.com().z();
    start_.altitude_min_m = start_.altitude_start_m;
    start_x_ = state.com().x();
  }
}

void FlightTally::add(const FlightState& state, const StepSample& sample) {
  speed_sum_ += sample.forward_speed;
  start_.clapped = start_.clapped || sample.clapping;
  start_.altitude_min_m = std::min(start_.altitude_min_m, state.com().z());
}

FlightSummary FlightTally::summary(const FlightState& state) const {
  FlightSummary s = start_;
  s.end_reason = state.end_reason();
  s.blew_up = state.blew_up();
  if (state.ended()) s.detail = state.end_detail();
  s.steps = state.step();
  s.flight_time_s = state.step() * state.dt();
  if (flying_ && state.end_reason() != EndReason::kNonviable) {
    s.mean_speed_m_s = state.step() > 0 ? speed_sum_ / state.step() : 0.0;
    s.altitude_end_m = state.com().z();
    s.distance_m = state.com().x() - start_x_;
  }
  return s;
}

namespace {

// One flight at options' sub-steps; `blew_up` says whether it ended in a sub-step.
FlightSummary fly_once(const CreatureModel& model, const SimOptions& options,
                       FlightRecording* recording, const StepObserver& observer, bool& blew_up) {
  FlightState state(model, options);
  FlightTally tally(model, state);
  const bool flying = state.body_count() > 0;
  if (recording != nullptr) {
    // The recording says how many sub-steps were taken, not "auto".
    SimOptions resolved = options;
    resolved.substeps = state.substeps();
    *recording = start_recording(model, resolved);
    for (const Impulse& imp : options.impulses) {
      const std::string detail =
          std::string(imp.kind == Impulse::Kind::kTorque ? "torque" : "force") +
          (imp.body_frame ? " (body frame)" : " (world frame)");
      recording->events.push_back({imp.start_step, "impulse_start", imp.value, detail});
      recording->events.push_back({imp.start_step + imp.steps, "impulse_end", imp.value, detail});
    }
    if (flying) record_frame(model, state, *recording);
  }
  bool stopped = false;
  while (!state.ended()) {
    const StepSample sample = step_flight(model, options, state);
    if (state.ended() && state.end_reason() == EndReason::kNonviable) break;
    tally.add(state, sample);
    if (recording != nullptr) record_frame(model, state, *recording);
    if (observer && !observer(state, sample, tally)) {
      stopped = true;
      break;
    }
  }
  FlightSummary summary = tally.summary(state);
  if (stopped && !state.ended()) {
    summary.detail = "stopped by the caller at step " + std::to_string(state.step());
  }
  if (recording != nullptr) {
    recording->summary = summary;
    recording->events.push_back(
        {summary.steps, end_reason_name(summary.end_reason), Vec3::Zero(), summary.detail});
    // Events sorted by step keep a renderer's scan simple; stable for equal steps.
    std::stable_sort(
        recording->events.begin(), recording->events.end(),
        [](const RecordedEvent& a, const RecordedEvent& b) { return a.step < b.step; });
  }
  blew_up = summary.blew_up;
  return summary;
}

}  // namespace

FlightSummary simulate_flight(const CreatureModel& model, const SimOptions& options,
                              FlightRecording* recording, const StepObserver& observer) {
  SimOptions o = options;
  int doublings = 0;
  if (options.substeps == 0 && model.viable) {
    o.substeps = resolve_substeps(model, options);
    doublings = substep_rule(options.integrator).blow_up_doublings;
  }
  for (;;) {
    bool blew_up = false;
    const FlightSummary s = fly_once(model, o, recording, observer, blew_up);
    if (!blew_up || doublings == 0 || 2 * o.substeps > kMaxSubsteps) return s;
    o.substeps *= 2;  // again from the launch: the recording and the observer start over
    --doublings;
  }
}

}  // namespace flyer
