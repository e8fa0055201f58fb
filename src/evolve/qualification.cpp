#include "evolve/qualification.h"

#include <array>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "model/development.h"
#include "model/substeps.h"

namespace flyer {
namespace {

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

struct Flown {
  int flights = 0;
  double cost_s = 0.0;
};

// One creature's flights at `substeps` (0: the automatic rule) << `level`: the cruise, and the
// evaluation read off its beginning unless it is the longer; at level 1 without the rule's
// cruise_convergence, the evaluation alone. Returns the flights flown and their cost. The
// rule's count is flown as it is, never doubled on a blow-up as simulate_flight would: a
// creature that blows up at it does not qualify.
Flown fly_level(const Genome& genome, const Species& species, const QualificationRule& rule,
                int substeps, const EvalOptions& how, int level, ConvergenceFlight& evaluation,
                ConvergenceFlight& cruise) {
  const int n = substeps > 0 ? substeps : automatic_substeps(genome, species, how);
  const double cost = 1 << level;  // a second at 2n sub-steps costs two at n
  if (level > 0 && !rule.cruise_convergence) {
    evaluation = fly_for_convergence(genome, species, rule.seconds, n << level, how);
    return {1, cost * rule.seconds};
  }
  if (rule.seconds <= rule.cruise_seconds) {
    cruise = fly_for_convergence(genome, species, rule.cruise_seconds, n << level, how,
                                 rule.seconds, &evaluation);
    return {1, cost * rule.cruise_seconds};
  }
  evaluation = fly_for_convergence(genome, species, rule.seconds, n << level, how);
  cruise = fly_for_convergence(genome, species, rule.cruise_seconds, n << level, how);
  return {2, cost * (rule.seconds + rule.cruise_seconds)};
}

// The cruise launched banked rule.banked_cruise_deg, at the sub-steps.
ConvergenceFlight fly_banked(const Genome& genome, const Species& species,
                             const QualificationRule& rule, int substeps, EvalOptions how) {
  const int n = substeps > 0 ? substeps : automatic_substeps(genome, species, how);
  how.launch_bank_deg = rule.banked_cruise_deg;
  return fly_for_convergence(genome, species, rule.cruise_seconds, n, how);
}

Qualification verdict(const Genome& genome, const Species& species, const QualificationRule& rule,
                      const ConvergenceCheck& evaluation, const ConvergenceCheck& cruise,
                      bool screened, const ConvergenceFlight* banked = nullptr) {
  const CreatureModel model = develop(genome, species);
  const Morphometrics& m = model.morphometrics;
  Qualification q;
  q.viable = model.viable;
  q.evaluation = evaluation;
  q.cruise = cruise;
  q.wing_loading_g_cm2 = m.wing_loading_g_cm2();
  q.aspect_ratio = m.aspect_ratio;
  q.morph_error = morphological_error(m, species);
  q.speed_ratio = m.v_mp_m_s > 0 ? q.cruise.flights[0].flight.mean_speed_m_s / m.v_mp_m_s : 0.0;
  q.max_tilt_deg = q.cruise.flights[0].max_tilt_deg;
  q.screened = screened;
  if (banked != nullptr) {
    q.banked = *banked;
    q.banked_flown = true;
  }
  q.failures = qualification_failures(q, species, rule);
  return q;
}

}  // namespace

std::vector<std::string> qualification_failures(const Qualification& q, const Species& species,
                                                const QualificationRule& rule) {
  if (!q.viable) return {"not viable"};
  std::vector<std::string> out;
  char text[200];
  if (!q.screened && !q.evaluation.converged()) {
    std::snprintf(text, sizeof text, "%g s flight not converged (", rule.seconds);
    out.push_back(text + joined(q.evaluation.differences) + ")");
  }
  // Converged (below) means the finer flight ends the same way, so a crash is checked once.
  const FlightSummary& cruise = q.cruise.flights.at(0).flight;
  if (cruise.end_reason != EndReason::kCompleted) {
    std::snprintf(text, sizeof text, "%g s flight ends %s at %.1f s", rule.cruise_seconds,
                  end_reason_name(cruise.end_reason), cruise.flight_time_s);
    out.push_back(text);
  }
  if (!q.screened && rule.cruise_convergence && !q.cruise.converged()) {
    std::snprintf(text, sizeof text, "%g s flight not converged (", rule.cruise_seconds);
    out.push_back(text + joined(q.cruise.differences) + ")");
  }
  if (!(q.speed_ratio >= rule.min_speed_ratio)) {
    std::snprintf(text, sizeof text, "%g s flight at %.3f V_mp (< %g)", rule.cruise_seconds,
                  q.speed_ratio, rule.min_speed_ratio);
    out.push_back(text);
  }
  if (!(q.max_tilt_deg <= rule.max_tilt_deg)) {
    std::snprintf(text, sizeof text, "%g s flight tumbles (tilted %.0f deg from upright, > %g)",
                  rule.cruise_seconds, q.max_tilt_deg, rule.max_tilt_deg);
    out.push_back(text);
  }
  if (q.banked_flown && q.banked.flight.end_reason != EndReason::kCompleted) {
    std::snprintf(text, sizeof text, "launched banked %g deg, the %g s flight ends %s at %.1f s",
                  rule.banked_cruise_deg, rule.cruise_seconds,
                  end_reason_name(q.banked.flight.end_reason), q.banked.flight.flight_time_s);
    out.push_back(text);
  }
  if (q.morph_error > 0) {
    std::snprintf(text, sizeof text,
                  "wings out of range (loading %.3f g/cm^2, range %g-%g; AR %.2f, range %g-%g)",
                  q.wing_loading_g_cm2, species.wing_loading_g_cm2.lo,
                  species.wing_loading_g_cm2.hi, q.aspect_ratio, species.aspect_ratio.lo,
                  species.aspect_ratio.hi);
    out.push_back(text);
  }
  return out;
}

std::vector<Qualification> qualify(const std::vector<Genome>& genomes,
                                   const std::vector<Species>& species,
                                   const QualificationRule& rule, int substeps, int threads,
                                   const EvalOptions& how, bool screen) {
  std::vector<Qualification> out(genomes.size());
  // One queue of flights: at n and 2n for every creature, 2n first (SPEC section 7 needs
  // only these two; 4n would more than double the cost). With the screen only n is
  // queued first; a creature that its flight at n does not fail goes to the queue's front at
  // 2n (ahead of the screens still queued), its flight at n reused.
  std::vector<std::array<ConvergenceFlight, 2>> evaluation(genomes.size()), cruise(genomes.size());
  std::vector<bool> fine(genomes.size(), false);  // flown at 2n
  // Level 2: the banked cruise, queued with the flight at 2n (after the screen, if any).
  const bool banked = rule.banked_cruise_deg != 0.0;
  std::vector<ConvergenceFlight> banked_flight(genomes.size());
  std::vector<bool> banked_done(genomes.size(), false);
  std::vector<Flown> flown(genomes.size());
  std::deque<std::pair<std::size_t, int>> queue;
  for (std::size_t g = 0; g < genomes.size() && !screen; ++g) queue.push_back({g, 1});
  for (std::size_t g = 0; g < genomes.size() && !screen && banked; ++g) queue.push_back({g, 2});
  for (std::size_t g = 0; g < genomes.size(); ++g) queue.push_back({g, 0});
  std::mutex mutex;
  std::condition_variable changed;
  int busy = 0;
  std::exception_ptr error;
  auto work = [&] {
    std::unique_lock lock(mutex);
    for (;;) {
      changed.wait(lock, [&] { return error || !queue.empty() || busy == 0; });
      if (error || queue.empty()) return;  // failed, or nothing queued and nothing flying
      const auto [g, level] = queue.front();
      queue.pop_front();
      ++busy;
      lock.unlock();
      ConvergenceFlight e, c;
      Flown flights;
      std::exception_ptr failed;
      bool passes = false;
      try {
        if (level == 2) {
          c = fly_banked(genomes[g], species[g], rule, substeps, how);
          flights = {1, rule.cruise_seconds};
        } else {
          flights = fly_level(genomes[g], species[g], rule, substeps, how, level, e, c);
        }
        if (level == 0 && screen) {
          ConvergenceCheck e1, c1;
          e1.flights = {e};
          c1.flights = {c};
          passes = verdict(genomes[g], species[g], rule, e1, c1, true).qualifies();
        }
      } catch (...) {
        failed = std::current_exception();
      }
      lock.lock();
      --busy;
      if (failed) {
        if (!error) error = failed;
      } else {
        if (level == 2) {
          banked_flight[g] = c;
          banked_done[g] = true;
        } else {
          evaluation[g][level] = e;
          cruise[g][level] = c;
        }
        if (level == 1) fine[g] = true;
        flown[g].flights += flights.flights;
        flown[g].cost_s += flights.cost_s;
        if (passes) queue.push_front({g, 1});
        if (passes && banked) queue.push_front({g, 2});
      }
      changed.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < std::max(1, threads); ++i) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  for (std::size_t g = 0; g < genomes.size(); ++g) {
    ConvergenceCheck e, c;
    e.flights.assign(evaluation[g].begin(), evaluation[g].begin() + (fine[g] ? 2 : 1));
    const bool fine_cruise = fine[g] && rule.cruise_convergence;
    c.flights.assign(cruise[g].begin(), cruise[g].begin() + (fine_cruise ? 2 : 1));
    if (fine[g]) e.differences = convergence_differences(e.flights[0], e.flights[1]);
    if (fine_cruise) c.differences = convergence_differences(c.flights[0], c.flights[1]);
    out[g] = verdict(genomes[g], species[g], rule, e, c, !fine[g],
                     banked_done[g] ? &banked_flight[g] : nullptr);
    out[g].flights_flown = flown[g].flights;
    out[g].cost_s = flown[g].cost_s;
  }
  return out;
}

}  // namespace flyer
