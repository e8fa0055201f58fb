// The convergence study (docs/RESULTS.md): flies genomes at a ladder of physics sub-step
// counts and writes, per genome and count, the outcome and whether the flight agrees with the
// one at twice the count (the criterion of src/evolve/convergence.h).
//   convergence_study --species NAME [--random K --seed S] [--ladder 1,2,4,8,16,32]
//                     [--auto] [--servo exact|euler] [--integrator midpoint|explicit]
//                     [--turn RAD] [--tau F] [--seconds 45] [--threads 2] [GENOME...] > out.csv
// --auto adds the automatic flight's count (the rule's, doubled on a blow-up as simulate_flight
// does; the column auto, with the rule's own in rule) and twice it to each genome's ladder.
// --turn and --tau replace the rule's joint-turn and time-constant bounds
// (src/model/substeps.h), to calibrate them; --write DIR writes the random genomes there.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "evolve/convergence.h"
#include "evolve/genetics.h"
#include "evolve/random.h"
#include "model/development.h"
#include "model/genome_io.h"
#include "model/substeps.h"

using namespace flyer;

int main(int argc, char** argv) {
  std::string species_name;
  int random_count = 0;
  unsigned long long seed = 1;
  double seconds = 45.0;
  int threads = 2;
  bool with_auto = false;
  double turn = 0.0, tau = 0.0;
  std::string write_dir;  // --write DIR: the random genomes as DIR/randomK.json, to fly again
  EvalOptions how;
  std::vector<int> ladder = {1, 2, 4, 8, 16, 32};
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--species") {
      species_name = next();
    } else if (a == "--random") {
      random_count = std::atoi(next().c_str());
    } else if (a == "--seed") {
      seed = std::strtoull(next().c_str(), nullptr, 10);
    } else if (a == "--seconds") {
      seconds = std::atof(next().c_str());
    } else if (a == "--threads") {
      threads = std::atoi(next().c_str());
    } else if (a == "--servo") {
      how.servo = next() == "euler" ? Servo::kEuler : Servo::kExact;
    } else if (a == "--integrator") {
      how.integrator = enum_from_name(kIntegratorNames, "--integrator", next());
    } else if (a == "--turn") {
      turn = std::atof(next().c_str());
    } else if (a == "--tau") {
      tau = std::atof(next().c_str());
    } else if (a == "--write") {
      write_dir = next();
    } else if (a == "--auto") {
      with_auto = true;
    } else if (a == "--ladder") {
      ladder.clear();
      std::stringstream ss(next());
      for (std::string p; std::getline(ss, p, ',');) ladder.push_back(std::atoi(p.c_str()));
    } else {
      files.push_back(a);
    }
  }
  try {
    std::vector<Genome> genomes;
    std::vector<std::string> labels;
    for (const std::string& f : files) {
      genomes.push_back(read_genome_file(f));
      labels.push_back(f);
    }
    if (random_count > 0) {
      const Species sp = load_species(species_name);
      Random rng(seed);
      for (int k = 0; k < random_count; ++k) {
        genomes.push_back(random_viable_genome(sp, rng));
        labels.push_back("random" + std::to_string(k));
        if (!write_dir.empty()) {
          write_genome_file(write_dir + "/" + labels.back() + ".json", genomes.back());
        }
      }
    }
    // Each genome's ladder: the fixed counts, plus its automatic count and twice it.
    std::vector<std::vector<int>> counts(genomes.size());
    std::vector<Species> species;
    std::vector<SubstepNeeds> needs;
    for (std::size_t g = 0; g < genomes.size(); ++g) {
      species.push_back(load_species(genomes[g].species));
      SubstepRule rule = substep_rule(how.integrator);
      if (turn > 0.0) rule.max_joint_turn_rad = turn;
      if (tau > 0.0) rule.max_step_per_time_constant = tau;
      needs.push_back(substep_needs(develop(genomes[g], species[g]), rule));
      counts[g] = ladder;
      if (with_auto) {
        counts[g].push_back(needs[g].substeps);
        counts[g].push_back(2 * needs[g].substeps);
      }
      std::sort(counts[g].begin(), counts[g].end());
      counts[g].erase(std::unique(counts[g].begin(), counts[g].end()), counts[g].end());
    }
    std::map<std::pair<std::size_t, int>, ConvergenceFlight> done;
    auto fly = [&](std::vector<std::pair<std::size_t, int>> tasks) {
      std::sort(tasks.begin(), tasks.end(), [](auto& a, auto& b) { return a.second > b.second; });
      std::vector<ConvergenceFlight> results(tasks.size());
      std::atomic<std::size_t> next{0};
      auto work = [&] {
        for (std::size_t t; (t = next++) < tasks.size();) {
          results[t] = fly_for_convergence(genomes[tasks[t].first], species[tasks[t].first],
                                           seconds, tasks[t].second, how);
        }
      };
      std::vector<std::thread> pool;
      for (int i = 1; i < threads; ++i) pool.emplace_back(work);
      work();
      for (auto& t : pool) t.join();
      for (std::size_t t = 0; t < tasks.size(); ++t) done[tasks[t]] = results[t];
    };
    std::vector<std::pair<std::size_t, int>> tasks;
    for (std::size_t g = 0; g < genomes.size(); ++g) {
      for (int n : counts[g]) tasks.push_back({g, n});
    }
    fly(tasks);
    // The automatic flight as simulate_flight flies it: a blow-up flown again at twice the
    // count, as often as the rule says; then the count kept, doubled, to test it.
    std::vector<int> kept(genomes.size());
    for (std::size_t g = 0; g < genomes.size(); ++g) kept[g] = needs[g].substeps;
    const int doublings = substep_rule(how.integrator).blow_up_doublings;
    for (int round = 0; with_auto && round < doublings; ++round) {
      std::vector<std::pair<std::size_t, int>> more;
      for (std::size_t g = 0; g < genomes.size(); ++g) {
        const int n = kept[g];
        if (!done[{g, n}].flight.blew_up || 2 * n > kMaxSubsteps) continue;
        kept[g] = 2 * n;
        if (!done.count({g, 2 * n})) more.push_back({g, 2 * n});
      }
      fly(more);
    }
    std::vector<std::pair<std::size_t, int>> tests;
    for (std::size_t g = 0; with_auto && g < genomes.size(); ++g) {
      counts[g].push_back(kept[g]);
      counts[g].push_back(2 * kept[g]);
      if (!done.count({g, 2 * kept[g]})) tests.push_back({g, 2 * kept[g]});
    }
    fly(tests);
    for (auto& c : counts) {
      std::sort(c.begin(), c.end());
      c.erase(std::unique(c.begin(), c.end()), c.end());
    }

    std::printf(
        "genome,frequency_hz,steps_per_wingbeat,tau_ms,joint_rate_rad_s,auto,substeps,end,flight_"
        "time_s,"
        "mean_speed_m_s,altitude_start_m,altitude_end_m,fitness,agrees_with_double,rule,detail\n");
    for (std::size_t g = 0; g < genomes.size(); ++g) {
      for (int n : counts[g]) {
        const ConvergenceFlight& f = done[{g, n}];
        const auto twice = done.find({g, 2 * n});
        const char* agrees = twice == done.end()                                 ? ""
                             : convergence_differences(f, twice->second).empty() ? "yes"
                                                                                 : "no";
        std::string detail = f.flight.detail;  // why it ended, as a CSV field
        for (char& c : detail) c = c == '"' ? '\'' : c;
        std::printf("%s,%.4g,%.4g,%.4g,%.4g,%d,%d,%s,%.3f,%.4f,%.3f,%.3f,%.5f,%s,%d,\"%s\"\n",
                    labels[g].c_str(), 1.0 / genomes[g].cycle_period, needs[g].steps_per_wingbeat,
                    1e3 * needs[g].aero_time_constant_s, needs[g].max_joint_rate_rad_s,
                    with_auto ? kept[g] : needs[g].substeps, n,
                    end_reason_name(f.flight.end_reason), f.flight.flight_time_s,
                    f.flight.mean_speed_m_s, f.flight.altitude_start_m, f.flight.altitude_end_m,
                    f.eval.fitness, agrees, needs[g].substeps, detail.c_str());
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "convergence_study: %s\n", e.what());
    return 2;
  }
  return 0;
}
