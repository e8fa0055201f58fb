// The convergence study's probe (docs/RESULTS.md, "Why coarse steps fly"): flies genomes at
// several sub-step counts, optionally holding the aerodynamic forces or the motor commands of
// each recorded step's first sub-step for the rest of it, and prints one line per flight.
//   probe_substeps [--seconds S] [--substeps 1,2,4,8] [--hold aero|motors|both]
//                  [--integrator midpoint|explicit] [--terms MIDSTEP,ERP,FINITE[,GYRO,PROJECT]]
//                  [--bank DEG] GENOME...
// --terms sets the step's terms one by one (src/model/sim_options.h, StepTerms), e.g. 1,0.2,0
// for the explicit step with forces at mid-step: the error budget of docs/RESULTS.md.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "model/development.h"
#include "model/genome_io.h"
#include "model/substeps.h"
#include "sim/flight.h"

using namespace flyer;

int main(int argc, char** argv) {
  double seconds = 45.0;
  std::vector<int> counts = {1, 2, 4, 8};
  std::string hold;
  Integrator integrator = Integrator::kCorrected;
  std::optional<StepTerms> terms;
  double bank = 0.0;    // --bank DEG: a banked launch (SimOptions::start_bank_deg)
  int trace_body = -1;  // --trace BODY: print that body's aerodynamic force per step (first 2 s)
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seconds" && i + 1 < argc) {
      seconds = std::atof(argv[++i]);
    } else if (a == "--substeps" && i + 1 < argc) {
      counts.clear();
      std::stringstream ss(argv[++i]);
      std::string part;
      while (std::getline(ss, part, ',')) counts.push_back(std::atoi(part.c_str()));
    } else if (a == "--trace" && i + 1 < argc) {
      trace_body = std::atoi(argv[++i]);
    } else if (a == "--bank" && i + 1 < argc) {
      bank = std::atof(argv[++i]);
    } else if (a == "--integrator" && i + 1 < argc) {
      integrator = enum_from_name(kIntegratorNames, "--integrator", argv[++i]);
    } else if (a == "--terms" && i + 1 < argc) {
      StepTerms t;
      int midstep = 0, finite = 0, gyro = 1, project = 0;
      if (std::sscanf(argv[++i], "%d,%lf,%d,%d,%d", &midstep, &t.erp, &finite, &gyro, &project) <
          3) {
        std::fprintf(stderr, "probe_substeps: --terms MIDSTEP,ERP,FINITE (e.g. 1,0.2,0)\n");
        return 2;
      }
      t.midstep_forces = midstep != 0;
      t.finite_rotation = finite != 0;
      t.gyroscopic = gyro != 0;
      t.project_joints = project != 0;
      terms = t;
    } else if (a == "--hold" && i + 1 < argc) {
      hold = argv[++i];
    } else {
      files.push_back(a);
    }
  }
  try {
    for (const std::string& f : files) {
      const Genome g = read_genome_file(f);
      const CreatureModel m = develop(g, load_species(g.species));
      const SubstepNeeds needs = substep_needs(m, integrator);
      std::printf("%s: %.3g steps/wingbeat, tau %.3g ms, auto %d\n", f.c_str(),
                  needs.steps_per_wingbeat, 1e3 * needs.aero_time_constant_s, needs.substeps);
      for (int n : counts) {
        SimOptions o;
        o.seconds = seconds;
        o.substeps = n;
        o.integrator = integrator;
        o.terms = terms;
        o.start_bank_deg = bank;
        o.hold_aero = hold == "aero" || hold == "both";
        o.hold_motors = hold == "motors" || hold == "both";
        FlightRecording rec;
        const FlightSummary s = simulate_flight(m, o, trace_body >= 0 ? &rec : nullptr);
        for (int k = 1; trace_body >= 0 && k < std::min(rec.frame_count(), 40); ++k) {
          const float* f = &rec.aero_forces[3 * (k * rec.body_count() + trace_body)];
          std::printf("    t %.3f  F %9.3f %9.3f %9.3f  angle0 %7.3f\n", rec.time[k], f[0], f[1],
                      f[2], rec.dof_angles[k * rec.dof_count()]);
        }
        std::printf("  n=%-4d %-9s %7.2f s  speed %7.3f m/s  altitude %7.2f -> %7.2f m%s%s\n", n,
                    end_reason_name(s.end_reason), s.flight_time_s, s.mean_speed_m_s,
                    s.altitude_start_m, s.altitude_end_m, hold.empty() ? "" : "  hold ",
                    hold.c_str());
        std::fflush(stdout);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "probe_substeps: %s\n", e.what());
    return 2;
  }
  return 0;
}
