// Cost of one simulation step of each shipped creature: the full step (controllers, patch
// aerodynamics, body drag, feedback torques, end checks) against a bare ODE skeleton with the
// same bodies and joints, its motors holding still. Target: full <= 1.25 x bare.
#include <benchmark/benchmark.h>

#include <memory>

#include "model/development.h"
#include "model/genome_io.h"
#include "sim/flight.h"
#include "sim/ode_world.h"

namespace flyer {
namespace {

CreatureModel creature(const std::string& species, const std::string& name) {
  const Genome g = read_genome_file(std::string(FLYER_ASSETS_DIR) + "/creatures/" + species + "/" +
                                    name + ".json");
  return develop(g, load_species(g.species));
}

SimOptions long_flight() {
  SimOptions o;
  o.seconds = 1e6;
  o.start_altitude = 1e6;  // never reaches the ground during a benchmark
  return o;
}

void full_step(benchmark::State& state, const std::string& species, const std::string& name) {
  const CreatureModel m = creature(species, name);
  const SimOptions o = long_flight();
  auto flight = std::make_unique<FlightState>(m, o);
  for (auto _ : state) {
    if (flight->ended() || flight->step() >= 45.0 / flight->dt()) {
      state.PauseTiming();
      flight = std::make_unique<FlightState>(m, o);
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(step_flight(m, o, *flight));
  }
  state.counters["bodies"] = static_cast<double>(m.bodies.size());
  state.counters["dofs"] = static_cast<double>(m.dofs.size());
  // One iteration is a recorded step of this many physics steps (the automatic rule).
  state.counters["substeps"] = static_cast<double>(flight->substeps());
}

void bare_step(benchmark::State& state, const std::string& species, const std::string& name) {
  const CreatureModel m = creature(species, name);
  const SimOptions o = long_flight();
  const double dt = m.species.time_step_s;
  auto make = [&] {
    auto w = std::make_unique<OdeWorld>(m, o, Vec3(0, 0, 1e6), Vec3(10, 0, 0));
    for (const DofModel& d : m.dofs) w->set_motor(d, 0.0, m.motor_max_torque);
    return w;
  };
  auto world = make();
  int steps = 0;
  for (auto _ : state) {
    if (++steps >= 45.0 / dt) {
      state.PauseTiming();
      world = make();
      steps = 0;
      state.ResumeTiming();
    }
    world->step(dt);
  }
}

const char* const kSpecies[] = {"small", "medium", "heavy"};
const char* const kNames[] = {"flapper", "glider"};

int register_all() {
  for (const char* s : kSpecies) {
    for (const char* n : kNames) {
      benchmark::RegisterBenchmark((std::string("full/") + s + "/" + n).c_str(), full_step, s, n)
          ->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark((std::string("bare/") + s + "/" + n).c_str(), bare_step, s, n)
          ->Unit(benchmark::kMicrosecond);
    }
  }
  return 0;
}
const int registered = register_all();

}  // namespace
}  // namespace flyer

BENCHMARK_MAIN();
