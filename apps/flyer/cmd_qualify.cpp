#include <cstdio>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "core/json_fields.h"
#include "evolve/qualification.h"
#include "model/genome_io.h"
#include "model/species.h"
#include "recording/flight_summary.h"

namespace flyer::cli {
namespace {

void print_flight(double seconds, const ConvergenceCheck& c) {
  const FlightSummary& f = c.flights[0].flight;
  std::printf("  %5.0f s: %-13s at %2d sub-steps, %-9s %6.1f s, %6.2f m/s, %6.2f -> %6.2f m\n",
              seconds,
              c.flights.size() < 2 ? "not tested"
              : c.converged()      ? "converged"
                                   : "NOT converged",
              c.flights[0].substeps, end_reason_name(f.end_reason), f.flight_time_s,
              f.mean_speed_m_s, f.altitude_start_m, f.altitude_end_m);
}

}  // namespace

OptionTable qualify_options() {
  OptionTable table(
      "qualify",
      "GENOME... [--seconds S] [--cruise-seconds C] [--min-speed-ratio R] [--max-tilt DEG] "
      "[--banked-cruise DEG] [--converge-evaluation-only] [--json]",
      "Whether each creature meets the rule for shipping it: flown at its sub-steps and at twice "
      "them (flyer converge's verdict, without its third flight), its --seconds evaluation "
      "converges; its "
      "--cruise-seconds flight converges (unless --converge-evaluation-only) and completes "
      "without crashing, at a mean speed of at "
      "least --min-speed-ratio times V_mp, its body never tilted more than --max-tilt from "
      "upright; and its wing loading and aspect ratio are inside the "
      "species' ranges. With --banked-cruise DEG the --cruise-seconds flight is flown again "
      "launched banked DEG at the sub-steps and must complete too. Exit 0 when every creature "
      "qualifies, 3 when one does not.");
  table.add(convergence_test_options());
  table.add(qualification_rule_options());
  table.add({flag_opt("json", "Print one JSON array")});
  return table;
}

int run_qualify(int argc, char** argv) {
  const OptionTable table = qualify_options();
  const Args r = table.parse(argc, argv);
  const GenomeFiles in = genome_files_from(r);
  const auto& args = in.paths;
  const auto& genomes = in.genomes;
  const auto& species = in.species;
  const QualificationRule rule = qualification_rule_from(r);
  const std::vector<Qualification> results =
      qualify(genomes, species, rule, substeps_from(r), convergence_threads_from(r),
              convergence_eval_options_from(r));

  bool all = true;
  Json out = Json::array();
  for (std::size_t g = 0; g < results.size(); ++g) {
    const Qualification& q = results[g];
    all = all && q.qualifies();
    if (r.flag("json")) {
      out.push_back({{"file", args[g]},
                     {"name", genomes[g].name},
                     {"species", species[g].name},
                     {"qualifies", q.qualifies()},
                     {"failures", q.failures},
                     {"speed_ratio", q.speed_ratio},
                     {"morph_error", q.morph_error},
                     {"max_tilt_deg", q.max_tilt_deg},
                     {"seconds", rule.seconds},
                     {"cruise_seconds", rule.cruise_seconds},
                     {"cruise_convergence_tested", rule.cruise_convergence},
                     {"evaluation", convergence_check_json(q.evaluation)},
                     {"cruise", convergence_check_json(q.cruise)}});
      if (q.banked_flown) {
        out.back()["banked_cruise_deg"] = rule.banked_cruise_deg;
        out.back()["banked"] = flight_summary_to_json(q.banked.flight);
      }
      continue;
    }
    const std::string name = genomes[g].name.empty() ? args[g] : genomes[g].name;
    std::printf("%s (%s): %s", name.c_str(), species[g].name.c_str(),
                q.qualifies() ? "qualifies" : "does NOT qualify");
    for (std::size_t k = 0; k < q.failures.size(); ++k) {
      std::printf("%s%s", k == 0 ? " (" : "; ", q.failures[k].c_str());
    }
    std::printf("%s\n", q.failures.empty() ? "" : ")");
    print_flight(rule.seconds, q.evaluation);
    print_flight(rule.cruise_seconds, q.cruise);
    std::printf("  cruise at %.2f V_mp, tilted up to %.0f deg, morphological error %.4g\n",
                q.speed_ratio, q.max_tilt_deg, q.morph_error);
    if (q.banked_flown) {
      const FlightSummary& b = q.banked.flight;
      std::printf("  launched banked %g deg: %s %.1f s, %.2f V_mp, %.2f -> %.2f m\n",
                  rule.banked_cruise_deg, end_reason_name(b.end_reason), b.flight_time_s,
                  b.v_mp_m_s > 0 ? b.mean_speed_m_s / b.v_mp_m_s : 0.0, b.altitude_start_m,
                  b.altitude_end_m);
    }
  }
  if (r.flag("json")) std::cout << out.dump(2) << "\n";
  return all ? 0 : 3;
}

}  // namespace flyer::cli
