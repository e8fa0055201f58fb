// The shipped creatures' reference flights (the cost issue; docs/RESULTS.md, "The same
// flights"): each genome flown 120 s, with its first 45 s read off the same flight, one JSON
// line per genome with both summaries and fitnesses.
//   reference_flights [--integrator midpoint|explicit] [--multiple K] [--threads 2] GENOME...
//       > ref.jsonl
//   reference_flights --compare ref.jsonl [--known GENOME:FLIGHT]... [--flights QUALIFY.json]
//       [--threads 2] GENOME...
// tests/data/reference_flights.jsonl was made from the repository root with
//   FLYER_ASSETS=assets build/tests/reference_flights --integrator explicit --multiple 4
//     assets/creatures/*/*.json
// --multiple K flies K times the integrator's automatic count (the reference: the explicit
// step at four times its count); without it, the automatic sub-steps as flights take them.
// --compare flies the default and holds it to ref.jsonl by SPEC section 7's criterion: one
// line per genome and flight, exit 3 when any differs but those named by --known (FLIGHT is
// evaluation or cruise; docs/RESULTS.md says why each differs). --flights takes the flights of
// the genomes that `flyer qualify --json` flew (QUALIFY.json: its 45 s evaluation and its 120 s
// cruise at the automatic sub-steps, the same flights bit for bit) instead of flying them
// again, and flies the others: cli.test_shipped_qualify's qualify, compared here.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "evolve/convergence.h"
#include "model/genome_io.h"

using namespace flyer;

namespace {

constexpr double kCruiseSeconds = 120.0;
constexpr double kEvaluationSeconds = 45.0;

struct Flights {
  ConvergenceFlight evaluation;  // the first 45 s
  ConvergenceFlight cruise;      // the whole 120 s
};

Json flight_json(const ConvergenceFlight& f) {
  Json j = flight_summary_to_json(f.flight);
  j["substeps"] = f.substeps;
  j["fitness"] = f.eval.fitness;
  return j;
}

ConvergenceFlight flight_from(const Json& j, const std::string& source) {
  ConvergenceFlight f;
  f.flight = flight_summary_from_json(j, source);
  f.substeps = j.at("substeps").get<int>();
  f.eval.fitness = j.at("fitness").get<double>();
  return f;
}

// The flights of `flyer qualify --json` output, by the genome file's absolute path: its
// evaluation's and its cruise's first flight (at the automatic sub-steps), where it flew both.
std::map<std::string, Flights> qualify_flights(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  const Json all = Json::parse(in);
  std::map<std::string, Flights> out;
  for (const Json& q : all) {
    const Json& e = q.at("evaluation").at("flights");
    const Json* c =
        q.contains("cruise") && !q.at("cruise").is_null() ? &q.at("cruise").at("flights") : nullptr;
    if (e.empty() || c == nullptr || c->empty()) continue;
    out[std::filesystem::absolute(q.at("file").get<std::string>()).lexically_normal().string()] = {
        flight_from(e.at(0), path), flight_from(c->at(0), path)};
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  EvalOptions how;
  int multiple = 0, threads = 2;
  std::string compare, flights_from;
  std::vector<std::string> known;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--integrator") {
      how.integrator = enum_from_name(kIntegratorNames, "--integrator", next());
    } else if (a == "--multiple") {
      multiple = std::atoi(next().c_str());
    } else if (a == "--threads") {
      threads = std::atoi(next().c_str());
    } else if (a == "--compare") {
      compare = next();
    } else if (a == "--known") {
      known.push_back(next());
    } else if (a == "--flights") {
      flights_from = next();
    } else {
      files.push_back(a);
    }
  }
  try {
    std::vector<Genome> genomes;
    std::vector<Species> species;
    for (const std::string& f : files) {
      genomes.push_back(read_genome_file(f));
      species.push_back(load_species(genomes.back().species));
    }
    std::vector<Flights> out(genomes.size());
    std::vector<bool> flown(genomes.size(), true);
    if (!flights_from.empty()) {
      // Qualify flies the default: the automatic sub-steps and integrator, nothing else.
      if (compare.empty() || multiple > 0 || how.integrator != EvalOptions{}.integrator) {
        throw std::runtime_error("--flights: with --compare, at the default step only");
      }
      const std::map<std::string, Flights> taken = qualify_flights(flights_from);
      for (std::size_t g = 0; g < genomes.size(); ++g) {
        const auto at = taken.find(std::filesystem::absolute(files[g]).lexically_normal().string());
        if (at == taken.end()) continue;
        out[g] = at->second;
        flown[g] = false;
      }
    }
    std::atomic<std::size_t> next{0};
    auto work = [&] {
      for (std::size_t g; (g = next++) < genomes.size();) {
        if (!flown[g]) continue;
        const int n = multiple > 0 ? multiple * automatic_substeps(genomes[g], species[g], how) : 0;
        out[g].cruise = fly_for_convergence(genomes[g], species[g], kCruiseSeconds, n, how,
                                            kEvaluationSeconds, &out[g].evaluation);
      }
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();

    if (compare.empty()) {
      for (std::size_t g = 0; g < genomes.size(); ++g) {
        const Json j = {{"file", files[g]},
                        {"integrator", enum_name(kIntegratorNames, how.integrator)},
                        {"evaluation", flight_json(out[g].evaluation)},
                        {"cruise", flight_json(out[g].cruise)}};
        std::printf("%s\n", j.dump().c_str());
      }
      return 0;
    }
    std::map<std::string, Json> reference;
    std::ifstream in(compare);
    for (std::string line; std::getline(in, line);) {
      const Json j = Json::parse(line);
      reference[j.at("file").get<std::string>()] = j;
    }
    int differing = 0, unexpected = 0;
    for (std::size_t g = 0; g < genomes.size(); ++g) {
      const auto ref = reference.find(files[g]);
      if (ref == reference.end()) {
        std::fprintf(stderr, "reference_flights: %s is not in %s\n", files[g].c_str(),
                     compare.c_str());
        return 2;
      }
      const std::pair<const char*, const ConvergenceFlight*> flights[] = {
          {"evaluation", &out[g].evaluation}, {"cruise", &out[g].cruise}};
      for (const auto& [name, flown] : flights) {
        const ConvergenceFlight fine = flight_from(ref->second.at(name), compare);
        const std::vector<std::string> d = convergence_differences(*flown, fine);
        const bool expected =
            std::find(known.begin(), known.end(), files[g] + ":" + name) != known.end();
        differing += !d.empty();
        unexpected += !d.empty() && !expected;
        std::printf("%s %s: %d sub-steps against the reference's %d: %s", files[g].c_str(), name,
                    flown->substeps, fine.substeps,
                    d.empty()  ? "agrees"
                    : expected ? "differs (known)"
                               : "DIFFERS");
        for (const std::string& s : d) std::printf("; %s", s.c_str());
        std::printf(" (end %s %.2f s, %.3f m/s, %.2f m; reference %.2f s, %.3f m/s, %.2f m)\n",
                    end_reason_name(flown->flight.end_reason), flown->flight.flight_time_s,
                    flown->flight.mean_speed_m_s, flown->flight.altitude_end_m,
                    fine.flight.flight_time_s, fine.flight.mean_speed_m_s,
                    fine.flight.altitude_end_m);
      }
    }
    std::printf("%d of %zu flights agree with the reference; %d of the others are known",
                static_cast<int>(2 * genomes.size()) - differing, 2 * genomes.size(),
                differing - unexpected);
    const auto read = std::count(flown.begin(), flown.end(), false);
    if (read > 0) {
      std::printf(" (the flights of %td genome%s read from %s)", read, read == 1 ? "" : "s",
                  flights_from.c_str());
    }
    std::printf("\n");
    return unexpected == 0 ? 0 : 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "reference_flights: %s\n", e.what());
    return 2;
  }
}
