#include "recording/recording_start.h"

#include "model/genome_io.h"

namespace flyer {

FlightRecording start_recording(const CreatureModel& model, const SimOptions& options) {
  FlightRecording r;
  r.genome = genome_to_json(model.genome);
  r.species_text = species_to_text(model.species);
  r.options = sim_options_to_json(options);
  r.name = model.genome.name;
  r.species = model.species.name;
  r.time_step_s = model.species.time_step_s;
  r.cycle_period_s = model.genome.cycle_period;
  r.morphometrics = model.morphometrics;
  for (const BodyModel& b : model.bodies) r.bodies.push_back({b.name, b.side, b.capsules});
  for (const MembraneModel& m : model.membranes) r.membrane_owner.push_back(m.owner);
  r.has_tail = model.tail.present;
  r.right_tip = model.right_tip;
  r.left_tip = model.left_tip;
  for (const DofModel& d : model.dofs) r.dof_names.push_back(d.name);
  return r;
}

FlightRecording neutral_recording(const CreatureModel& model, const Vec3& origin) {
  FlightRecording r = start_recording(model, SimOptions{});
  auto push3 = [](std::vector<float>& out, const Vec3& v) {
    out.insert(out.end(),
               {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())});
  };
  double mass = 0.0;
  Vec3 com = Vec3::Zero();
  for (const BodyModel& b : model.bodies) {
    push3(r.poses, origin + b.com);
    r.poses.insert(r.poses.end(), {1.0f, 0.0f, 0.0f, 0.0f});
    push3(r.aero_forces, Vec3::Zero());
    com += b.mass * (origin + b.com);
    mass += b.mass;
  }
  for (const MembraneModel& m : model.membranes) {
    for (const BodyPoint& p : m.vertices)
      push3(r.membranes, origin + model.bodies[p.body].com + p.local);
  }
  if (model.tail.present) {
    for (const Vec3& t : model.tail.vertices) push3(r.tail, origin + model.bodies[0].com + t);
  }
  r.dof_angles.assign(model.dofs.size(), 0.0f);
  r.dof_torques.assign(model.dofs.size(), 0.0f);
  r.time.push_back(0.0);
  com /= mass > 0.0 ? mass : 1.0;
  r.com.insert(r.com.end(), {com.x(), com.y(), com.z()});
  r.com_velocity.insert(r.com_velocity.end(), {0.0, 0.0, 0.0});
  return r;
}

}  // namespace flyer
