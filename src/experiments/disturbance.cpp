#include "experiments/disturbance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "core/error.h"
#include "sim/flight.h"

namespace flyer {

Vec3 disturbance_torque(const DisturbanceSpec& s) {
  switch (s.axis) {
    case DisturbanceAxis::kPitchUp:
      return Vec3(0, -s.torque, 0);
    case DisturbanceAxis::kPitchDown:
      return Vec3(0, s.torque, 0);
    case DisturbanceAxis::kRoll:
      return Vec3(s.torque, 0, 0);
  }
  return Vec3::Zero();
}

namespace {

ProfileRow::State state_at(const FlightRecording& r, int frame) {
  const int f = std::min(frame, r.frame_count() - 1);
  const Attitude a = attitude_of(r.orientation(f, 0));
  const Vec3 c = r.com_at(f);
  return {c.z(),
          rad_to_deg(a.pitch),
          rad_to_deg(a.roll),
          rad_to_deg(a.yaw),
          r.com_velocity_at(f).norm(),
          c,
          r.point(f, r.right_tip),
          r.point(f, r.left_tip)};
}

// The disturbed body's rotation away from the undisturbed one, in the undisturbed body's
// frame: (roll about f, pitch nose-up about -l, yaw about u) in degrees. Unlike Euler angles
// it stays meaningful when the flight turns vertical (as it does without gravity).
Vec3 relative_rotation_deg(const FlightRecording& disturbed, const FlightRecording& undisturbed,
                           int frame) {
  const int fd = std::min(frame, disturbed.frame_count() - 1);
  const int fu = std::min(frame, undisturbed.frame_count() - 1);
  const Quat q = undisturbed.orientation(fu, 0).conjugate() * disturbed.orientation(fd, 0);
  const Eigen::AngleAxisd aa(q.normalized());
  const Vec3 w = aa.angle() * aa.axis();
  return {rad_to_deg(w.x()), -rad_to_deg(w.y()), rad_to_deg(w.z())};
}

double wrap_deg(double d) {
  while (d > 180.0) d -= 360.0;
  while (d < -180.0) d += 360.0;
  return d;
}

}  // namespace

const char* roll_path_name(RollPath p) {
  return enum_name(kRollPathNames, p);
}

RollPath classify_roll_path(bool crashed, bool levelled, double altitude_lost_m,
                            double start_altitude_m) {
  if (crashed) return RollPath::kCrash;
  if (levelled) return RollPath::kLevelsOut;
  return altitude_lost_m > 0.25 * start_altitude_m ? RollPath::kFallingSpiral
                                                   : RollPath::kFlatSpiral;
}

double settle_before_impulse_s(const CreatureModel& model, int substeps, bool gravity,
                               double settle_s) {
  constexpr double kFraction = 0.3;
  SimOptions o;
  o.substeps = substeps;
  o.gravity = gravity;
  o.seconds = settle_s / kFraction;
  return std::min(settle_s, kFraction * simulate_flight(model, o).flight_time_s);
}

DisturbanceResult run_disturbance(const CreatureModel& model, const DisturbanceSpec& spec) {
  if (!model.viable) throw InputError("the creature is not viable: " + model.problems.front());
  const double dt = model.species.time_step_s;
  const int start = static_cast<int>(std::lround(spec.settle_s / dt));
  SimOptions o;
  o.gravity = spec.gravity;
  o.substeps = spec.substeps;
  o.seconds = (start + spec.after_steps) * dt;
  FlightRecording undisturbed, disturbed;
  simulate_flight(model, o, &undisturbed);
  o.impulses.push_back({Impulse::Kind::kTorque, start, spec.steps, disturbance_torque(spec), true});
  simulate_flight(model, o, &disturbed);
  if (undisturbed.frame_count() <= start) {
    throw InputError("the creature does not fly the " + format_number(spec.settle_s) +
                     " s before the impulse even undisturbed (it " +
                     end_reason_name(undisturbed.summary.end_reason) + " after " +
                     format_number(undisturbed.summary.flight_time_s) + " s)");
  }
  return measure_disturbance(spec, start, dt, std::move(disturbed), std::move(undisturbed));
}

DisturbanceResult measure_disturbance(const DisturbanceSpec& spec, int start, double dt,
                                      FlightRecording disturbed, FlightRecording undisturbed) {
  if (start < 0 || disturbed.frame_count() <= start || undisturbed.frame_count() <= start) {
    throw InputError("a disturbance needs both flights to reach the impulse at step " +
                     std::to_string(start));
  }
  DisturbanceResult out;
  out.spec = spec;
  out.disturbed = std::move(disturbed);
  out.undisturbed = std::move(undisturbed);
  // Profiles aligned at the impulse; a flight that ended early keeps its last state.
  const bool pitch = spec.axis != DisturbanceAxis::kRoll;
  double peak = 0.0;
  int peak_step = 0;
  for (int k = 0; k <= spec.after_steps; ++k) {
    ProfileRow row;
    row.step = k;
    row.time_s = k * dt;
    row.disturbed = state_at(out.disturbed, start + k);
    row.undisturbed = state_at(out.undisturbed, start + k);
    // A roll is read as the bank angles' difference: a rotation about the forward axis, like
    // the pitch's, would count the pitch once the heading has turned (a creature that levels
    // out on a new heading would never be back).
    row.deviation_deg = pitch ? relative_rotation_deg(out.disturbed, out.undisturbed, start + k).y()
                              : wrap_deg(row.disturbed.roll_deg - row.undisturbed.roll_deg);
    out.profile.push_back(row);
    const double dev = row.deviation_deg;
    if (start + k < out.disturbed.frame_count() && std::abs(dev) > std::abs(peak)) {
      peak = dev;
      peak_step = k;
    }
  }
  // Return: the first step after the peak from which the deviation stays within 10% of it.
  const int flown = std::min(spec.after_steps, out.disturbed.frame_count() - 1 - start);
  int back = -1;
  for (int k = flown; k >= peak_step; --k) {
    if (std::abs(out.profile[k].deviation_deg) > 0.1 * std::abs(peak)) break;
    back = k;
  }
  const bool crashed = out.disturbed.summary.end_reason != EndReason::kCompleted;
  const ProfileRow& last = out.profile[flown];
  const double altitude_lost = last.undisturbed.altitude_m - last.disturbed.altitude_m;
  Json m;
  m["axis"] = spec.axis == DisturbanceAxis::kPitchUp     ? "pitch_up"
              : spec.axis == DisturbanceAxis::kPitchDown ? "pitch_down"
                                                         : "roll";
  m["torque_n_m"] = spec.torque;
  m["steps"] = spec.steps;
  m["gravity"] = spec.gravity;
  m["impulse_step"] = start;
  // The immediate response: the deviation when the torque stops acting.
  m["deviation_at_release_deg"] = out.profile[std::min(spec.steps, spec.after_steps)].deviation_deg;
  m["peak_deviation_deg"] = peak;
  m["peak_step"] = peak_step;
  m["return_within_10pct_s"] = back >= 0 && !crashed ? Json(back * dt) : Json();
  m["altitude_lost_m"] = altitude_lost;
  m["crashed"] = crashed;
  m["end_reason"] = end_reason_name(out.disturbed.summary.end_reason);
  m["flown_after_impulse_s"] = flown * dt;
  if (!pitch) {
    // The path after a roll: how far the heading turned and whether height was kept.
    double turned = 0.0;
    for (int k = 1; k <= flown; ++k) {
      turned += wrap_deg(out.profile[k].disturbed.yaw_deg - out.profile[k - 1].disturbed.yaw_deg);
    }
    const double start_altitude = out.profile.front().disturbed.altitude_m;
    m["heading_change_deg"] = turned;
    // Levelled: banked, then back within 10% for the window's last quarter at least (5 s of the
    // default 20), not a swing through level at its end.
    const bool levelled = peak != 0.0 && back >= 0 && flown - back >= flown / 4;
    m["path"] =
        roll_path_name(classify_roll_path(crashed, levelled, altitude_lost, start_altitude));
  }
  out.metrics = m;
  return out;
}

std::string profile_csv(const DisturbanceResult& r) {
  std::string out = "step,time_s,deviation_deg";
  for (const char* who : {"disturbed", "undisturbed"}) {
    for (const char* col : {"altitude_m", "pitch_deg", "roll_deg", "yaw_deg", "speed_m_s",
                            "com_x_m", "com_y_m", "com_z_m", "tip_r_x_m", "tip_r_y_m", "tip_r_z_m",
                            "tip_l_x_m", "tip_l_y_m", "tip_l_z_m"}) {
      out += std::string(",") + who + "_" + col;
    }
  }
  out += "\n";
  char buf[64];
  auto add = [&](double x) {
    std::snprintf(buf, sizeof buf, ",%.9g", x);
    out += buf;
  };
  for (const ProfileRow& row : r.profile) {
    std::snprintf(buf, sizeof buf, "%d,%.9g,%.9g", row.step, row.time_s, row.deviation_deg);
    out += buf;
    for (const ProfileRow::State* s : {&row.disturbed, &row.undisturbed}) {
      for (double x : {s->altitude_m, s->pitch_deg, s->roll_deg, s->yaw_deg, s->speed_m_s}) add(x);
      for (const Vec3* v : {&s->com, &s->tip_right, &s->tip_left}) {
        add(v->x());
        add(v->y());
        add(v->z());
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace flyer
