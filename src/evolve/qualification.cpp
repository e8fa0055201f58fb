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

// The evaluation and cruise tests of `genomes` with `flights` flights each (1: the sub-steps
// alone). The evaluation is the cruise's beginning (the same bits), unless it is the longer one.
void fly_tests(const std::vector<Genome>& genomes, const std::vector<Species>& species,
               const QualificationRule& rule, int substeps, int threads, const EvalOptions& how,
               int flights, std::vector<ConvergenceCheck>& evaluation,
               std::vector<ConvergenceCheck>& cruise) {
  if (rule.seconds <= rule.cruise_seconds) {
    cruise = check_convergence(genomes, species, rule.cruise_seconds, substeps, threads, how,
                               flights, rule.seconds, &evaluation);
  } else {
    evaluation = check_convergence(genomes, species, rule.seconds, substeps, threads, how, flights);
    cruise =
        check_convergence(genomes, species, rule.cruise_seconds, substeps, threads, how, flights);
  }
}

Qualification verdict(const Genome& genome, const Species& species, const QualificationRule& rule,
                      const ConvergenceCheck& evaluation, const ConvergenceCheck& cruise,
                      bool screened) {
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
  if (!q.screened && !q.cruise.converged()) {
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
                                   const EvalOptions& how, bool screen) {
  std::vector<Qualification> out(genomes.size());
  std::vector<std::size_t> rest;  // those that fly at n and 2n
  std::vector<ConvergenceCheck> evaluation;
  std::vector<ConvergenceCheck> cruise;
  if (screen) {
    fly_tests(genomes, species, rule, substeps, threads, how, 1, evaluation, cruise);
    for (std::size_t g = 0; g < genomes.size(); ++g) {
      out[g] = verdict(genomes[g], species[g], rule, evaluation[g], cruise[g], true);
      if (out[g].qualifies()) rest.push_back(g);
    }
  } else {
    for (std::size_t g = 0; g < genomes.size(); ++g) rest.push_back(g);
  }
  if (rest.empty()) return out;
  // The verdict needs n and 2n only (SPEC section 7); 4n would more than double the cost.
  std::vector<Genome> rest_genomes;
  std::vector<Species> rest_species;
  for (std::size_t g : rest) {
    rest_genomes.push_back(genomes[g]);
    rest_species.push_back(species[g]);
  }
  fly_tests(rest_genomes, rest_species, rule, substeps, threads, how, 2, evaluation, cruise);
  for (std::size_t k = 0; k < rest.size(); ++k) {
    out[rest[k]] = verdict(rest_genomes[k], rest_species[k], rule, evaluation[k], cruise[k], false);
  }
  return out;
}

}  // namespace flyer
