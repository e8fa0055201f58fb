// soak_random_genomes COUNT [SECONDS] [SEED]: COUNT random viable genomes per species drawn at
// the corners of their ranges (every uniform draw lands on an end of its range half the time),
// each developed and flown SECONDS (default 2) with the converged default. Every flight must end
// completed, crashed or nonviable with finite numbers; prints the counts per species (the
// figures of docs/RELIABILITY.md) and exits 1 at the first flight that does not.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "evolve/genetics.h"
#include "evolve/random.h"
#include "model/development.h"
#include "model/species.h"
#include "sim/flight.h"

namespace {

bool finite(const flyer::FlightSummary& s) {
  return std::isfinite(s.flight_time_s) && std::isfinite(s.mean_speed_m_s) &&
         std::isfinite(s.altitude_end_m) && std::isfinite(s.altitude_min_m) &&
         std::isfinite(s.distance_m);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace flyer;
  if (argc < 2) {
    std::fprintf(stderr, "usage: soak_random_genomes COUNT [SECONDS] [SEED]\n");
    return 2;
  }
  const int count = std::atoi(argv[1]);
  const double seconds = argc > 2 ? std::atof(argv[2]) : 2.0;
  const std::uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  std::printf("%-8s %8s %8s %10s %8s %10s %8s\n", "species", "genomes", "redrawn", "completed",
              "crashed", "nonviable", "wall_s");
  for (const char* name : {"small", "medium", "heavy"}) {
    const Species species = load_species(name);
    Random rng(seed);
    rng.set_corner_bias(0.5);
    std::map<EndReason, int> ends;
    long redrawn = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < count; ++i) {
      Genome g = random_genome(species, rng);
      while (!is_viable(g, species)) {
        ++redrawn;
        g = random_genome(species, rng);
      }
      SimOptions o;
      o.seconds = seconds;
      const FlightSummary s = simulate_flight(develop(g, species), o);
      if (!finite(s)) {
        std::fprintf(stderr, "%s genome %d: a flight with non-finite numbers\n", name, i);
        return 1;
      }
      // What each end means: a completed flight flew every step, a crash ended early, and a
      // non-viable flight says why.
      const int steps = o.step_count(species.time_step_s);
      const bool consistent = s.end_reason == EndReason::kCompleted   ? s.steps == steps
                              : s.end_reason == EndReason::kCrashed   ? s.steps <= steps
                              : s.end_reason == EndReason::kNonviable ? !s.detail.empty()
                                                                      : false;
      if (!consistent) {
        std::fprintf(stderr, "%s genome %d: ended %s after %d of %d steps (%s)\n", name, i,
                     end_reason_name(s.end_reason), s.steps, steps, s.detail.c_str());
        return 1;
      }
      ++ends[s.end_reason];
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%-8s %8d %8ld %10d %8d %10d %8.1f\n", name, count, redrawn,
                ends[EndReason::kCompleted], ends[EndReason::kCrashed], ends[EndReason::kNonviable],
                wall);
  }
  return 0;
}
