#include "evolve/qualification.h"

#include <cstdio>

#include "model/development.h"

namespace flyer {
namespace {

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

}  // namespace

std::vector<std::string> qualification_failures(const Qualification& q, const Species& species,
                                                const QualificationRule& rule) {
  if (!q.viable) return {"not viable"};
  std::vector<std::string> out;
  char text[200];
  if (!q.evaluation.converged()) {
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
  if (!q.cruise.converged()) {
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
                                   const EvalOptions& how) {
  // The verdict needs n and 2n only (SPEC section 7); 4n would more than double the cost. The
  // evaluation is the cruise's beginning (the same bits), unless it is the longer one.
  std::vector<ConvergenceCheck> evaluation;
  std::vector<ConvergenceCheck> cruise;
  if (rule.seconds <= rule.cruise_seconds) {
    cruise = check_convergence(genomes, species, rule.cruise_seconds, substeps, threads, how, 2,
                               rule.seconds, &evaluation);
  } else {
    evaluation = check_convergence(genomes, species, rule.seconds, substeps, threads, how, 2);
    cruise = check_convergence(genomes, species, rule.cruise_seconds, substeps, threads, how, 2);
  }
  std::vector<Qualification> out(genomes.size());
  for (std::size_t g = 0; g < genomes.size(); ++g) {
    Qualification& q = out[g];
    const CreatureModel model = develop(genomes[g], species[g]);
    const Morphometrics& m = model.morphometrics;
    q.viable = model.viable;
    q.evaluation = evaluation[g];
    q.cruise = cruise[g];
    q.wing_loading_g_cm2 = m.wing_loading_g_cm2();
    q.aspect_ratio = m.aspect_ratio;
    q.morph_error = morphological_error(m, species[g]);
    q.speed_ratio = m.v_mp_m_s > 0 ? q.cruise.flights[0].flight.mean_speed_m_s / m.v_mp_m_s : 0.0;
    q.max_tilt_deg = q.cruise.flights[0].max_tilt_deg;
    q.failures = qualification_failures(q, species[g], rule);
  }
  return out;
}

}  // namespace flyer
