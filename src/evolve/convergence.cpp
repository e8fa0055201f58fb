#include "evolve/convergence.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <thread>

#include "model/development.h"
#include "model/substeps.h"

namespace flyer {
namespace {

std::string describe(const char* what, double a, double b, const char* unit, double allowed,
                     bool relative) {
  char text[200];
  if (relative) {
    const double scale = std::max(std::abs(a), std::abs(b));
    std::snprintf(text, sizeof text, "%s %.4g vs %.4g%s (%.1f%% > %.0f%%)", what, a, b, unit,
                  scale > 0 ? 100.0 * std::abs(a - b) / scale : 0.0, 100.0 * allowed);
  } else {
    std::snprintf(text, sizeof text, "%s %.4g vs %.4g%s (%.3g > %.3g%s)", what, a, b, unit,
                  std::abs(a - b), allowed, unit);
  }
  return text;
}

bool within(double a, double b, double relative) {
  return std::abs(a - b) <= relative * std::max(std::abs(a), std::abs(b));
}

}  // namespace

ConvergenceFlight fly_for_convergence(const Genome& genome, const Species& species, double seconds,
                                      int substeps, const EvalOptions& how, double prefix_seconds,
                                      ConvergenceFlight* prefix) {
  EvalOptions o = how;
  o.fitness.eval_seconds = seconds;
  ConvergenceFlight out;
  // Early termination never applies here (the threshold below is -infinity). At the automatic
  // sub-steps the flight may be flown again at more (simulate_flight): out.substeps says.
  o.substeps = substeps;
  EvalPrefix first{prefix_seconds, {}, {}};
  SimOptions first_sim;
  first_sim.seconds = prefix_seconds;
  const int first_steps = prefix != nullptr ? first_sim.step_count(species.time_step_s) : -1;
  double first_tilt = 0.0;
  out.eval = evaluate_genome(
      genome, species, o, -INFINITY, &out.flight,
      [&](const FlightState& s) {
        if (s.step() == 1) out.max_tilt_deg = first_tilt = 0.0;      // flown again from its launch
        const Vec3 up = s.body_pose(0).orientation * Vec3::UnitZ();  // body 0: the central body
        out.max_tilt_deg =
            std::max(out.max_tilt_deg, rad_to_deg(std::acos(std::clamp(up.z(), -1.0, 1.0))));
        if (s.step() <= first_steps) first_tilt = out.max_tilt_deg;
      },
      prefix != nullptr ? &first : nullptr);
  out.substeps = out.flight.substeps;
  if (prefix != nullptr) *prefix = {out.substeps, first.flight, first.eval, first_tilt};
  return out;
}

std::vector<std::string> convergence_differences(const ConvergenceFlight& a,
                                                 const ConvergenceFlight& b,
                                                 const ConvergenceTolerance& tol) {
  std::vector<std::string> out;
  const FlightSummary& fa = a.flight;
  const FlightSummary& fb = b.flight;
  if (fa.end_reason != fb.end_reason) {
    out.push_back(std::string("ends ") + end_reason_name(fa.end_reason) + " vs " +
                  end_reason_name(fb.end_reason));
  } else if (fa.end_reason != EndReason::kCompleted &&
             !within(fa.flight_time_s, fb.flight_time_s, tol.flight_time)) {
    out.push_back(
        describe("flight time", fa.flight_time_s, fb.flight_time_s, " s", tol.flight_time, true));
  }
  if (fa.steps == 0 && fb.steps == 0) return out;  // neither flew: nothing more to compare
  if (!within(fa.mean_speed_m_s, fb.mean_speed_m_s, tol.mean_speed)) {
    out.push_back(
        describe("mean speed", fa.mean_speed_m_s, fb.mean_speed_m_s, " m/s", tol.mean_speed, true));
  }
  const double change = std::max(std::abs(fa.altitude_end_m - fa.altitude_start_m),
                                 std::abs(fb.altitude_end_m - fb.altitude_start_m));
  const double allowed = std::max(tol.altitude_m, tol.altitude_change * change);
  if (!(std::abs(fa.altitude_end_m - fb.altitude_end_m) <= allowed)) {
    out.push_back(
        describe("end altitude", fa.altitude_end_m, fb.altitude_end_m, " m", allowed, false));
  }
  if (!within(a.eval.fitness, b.eval.fitness, tol.fitness)) {
    out.push_back(describe("fitness", a.eval.fitness, b.eval.fitness, "", tol.fitness, true));
  }
  return out;
}

ConvergenceCheck check_convergence(const Genome& genome, const Species& species, double seconds,
                                   int substeps, const EvalOptions& how) {
  return check_convergence(std::vector<Genome>{genome}, std::vector<Species>{species}, seconds,
                           substeps, 1, how)
      .front();
}

std::vector<ConvergenceCheck> check_convergence(const std::vector<Genome>& genomes,
                                                const std::vector<Species>& species, double seconds,
                                                int substeps, int threads, const EvalOptions& how,
                                                int flights, double prefix_seconds,
                                                std::vector<ConvergenceCheck>* prefix) {
  const int levels = std::clamp(flights, 1, 3);
  std::vector<ConvergenceCheck> out(genomes.size());
  if (prefix != nullptr) prefix->assign(genomes.size(), {});
  std::vector<int> base(genomes.size());
  for (std::size_t g = 0; g < genomes.size(); ++g) {
    out[g].flights.resize(levels);
    if (prefix != nullptr) (*prefix)[g].flights.resize(levels);
    base[g] = substeps > 0 ? substeps : automatic_substeps(genomes[g], species[g], how);
  }
  // Tasks in decreasing cost (4n first), so the slowest flights do not start last.
  std::vector<std::pair<std::size_t, int>> tasks;
  for (int k = levels - 1; k >= 0; --k) {
    for (std::size_t g = 0; g < genomes.size(); ++g) tasks.push_back({g, k});
  }
  // The flight under test at the automatic sub-steps is flown as the automatic rule flies it
  // (a blow-up flown again at twice the count); the others at fixed multiples of its count.
  auto fly_all = [&](const std::vector<std::pair<std::size_t, int>>& todo) {
    std::atomic<std::size_t> next{0};
    std::vector<std::exception_ptr> errors(todo.size());
    auto work = [&] {
      for (std::size_t t; (t = next++) < todo.size();) {
        const auto [g, k] = todo[t];
        try {
          out[g].flights[k] = fly_for_convergence(
              genomes[g], species[g], seconds, k == 0 && substeps == 0 ? 0 : base[g] << k, how,
              prefix_seconds, prefix != nullptr ? &(*prefix)[g].flights[k] : nullptr);
        } catch (...) {
          errors[t] = std::current_exception();
        }
      }
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < std::max(1, threads); ++i) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    for (const std::exception_ptr& e : errors) {
      if (e) std::rethrow_exception(e);
    }
  };
  fly_all(tasks);
  // A flight under test that was flown again at more sub-steps: its 2n and 4n again.
  std::vector<std::pair<std::size_t, int>> again;
  for (std::size_t g = 0; g < genomes.size(); ++g) {
    if (out[g].flights[0].substeps == base[g]) continue;
    base[g] = out[g].flights[0].substeps;
    for (int k = levels - 1; k >= 1; --k) again.push_back({g, k});
  }
  fly_all(again);
  auto compare = [&](ConvergenceCheck& c) {
    if (levels == 1) return;
    c.differences = convergence_differences(c.flights[0], c.flights[1]);
    if (levels == 3) c.fine_differences = convergence_differences(c.flights[1], c.flights[2]);
  };
  for (ConvergenceCheck& c : out) compare(c);
  if (prefix != nullptr) {
    for (ConvergenceCheck& c : *prefix) compare(c);
  }
  return out;
}

}  // namespace flyer
