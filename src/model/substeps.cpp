#include "model/substeps.h"

#include <algorithm>
#include <cmath>

namespace flyer {
namespace {

// The corrected and midpoint steps' bounds, from the calibration in docs/RESULTS.md.
constexpr double kJointTurnRad = 0.1;
constexpr int kBlowUpDoublings = 3;

}  // namespace

SubstepRule substep_rule(Integrator integrator) {
  SubstepRule r;
  if (integrator != Integrator::kExplicit) {
    r.max_joint_turn_rad = kJointTurnRad;
    r.blow_up_doublings = kBlowUpDoublings;
  }
  return r;
}

SubstepNeeds substep_needs(const CreatureModel& model, Integrator integrator, double speed) {
  return substep_needs(model, substep_rule(integrator), speed);
}

SubstepNeeds substep_needs(const CreatureModel& model, const SubstepRule& rule, double speed) {
  SubstepNeeds out;
  const double dt = model.species.time_step_s;
  out.steps_per_wingbeat = model.genome.cycle_period / dt;
  if (speed < 0.0) speed = model.morphometrics.v_mp_m_s;
  // Membrane area carried by each body (the patch forces act on the owner).
  std::vector<double> area(model.bodies.size(), 0.0);
  for (const MembraneModel& m : model.membranes) area[m.owner] += m.neutral_area;
  constexpr double kRho = 1.21;  // kg/m^3, SPEC section 1
  const double slope = model.wing_curves.lift_slope();
  double tau = INFINITY;
  for (std::size_t i = 1; i < model.bodies.size(); ++i) {
    const double damping = 0.5 * kRho * area[i] * std::abs(speed) * slope;  // N s/m
    if (damping > 0.0) tau = std::min(tau, model.bodies[i].mass / damping);
  }
  out.aero_time_constant_s = tau;
  // In each span of eq. (1), dU/dphase peaks mid-span at pi/2 |u_n - u_n+1| / span.
  double rate = 0.0;
  for (const DofModel& d : model.dofs) {
    const ControlPoints& p = d.controller.points();  // sorted by phase
    for (std::size_t k = 0; p.size() > 1 && k < p.size(); ++k) {
      const ControlPoint& a = p[k];
      const ControlPoint& b = p[(k + 1) % p.size()];
      double span = b.phase - a.phase;
      if (span <= 0.0) span += 1.0;
      rate = std::max(rate, 0.5 * kPi * std::abs(a.u - b.u) / span);
    }
  }
  out.max_joint_rate_rad_s = rate * model.species.joint_range_rad / model.genome.cycle_period;
  double n = 1.0;
  n = std::max(n, std::ceil(rule.min_steps_per_wingbeat / out.steps_per_wingbeat - 1e-9));
  if (std::isfinite(tau) && tau > 0.0) {
    n = std::max(n, std::ceil(dt / (rule.max_step_per_time_constant * tau) - 1e-9));
  }
  n = std::max(n, std::ceil(out.max_joint_rate_rad_s * dt / rule.max_joint_turn_rad - 1e-9));
  out.substeps = static_cast<int>(std::min<double>(n, kMaxSubsteps));
  return out;
}

int resolve_substeps(const CreatureModel& model, const SimOptions& options) {
  if (options.substeps > 0) return options.substeps;
  if (!model.viable) return 1;
  return substep_needs(model, options.integrator, options.start_speed.value_or(-1.0)).substeps;
}

}  // namespace flyer
