#include "sim/ode_world.h"

#include <cstdarg>
#include <cstdio>
#include <mutex>

#include "core/math.h"

namespace flyer {
namespace {

Vec3 to_vec(const dReal* v) {
  return {v[0], v[1], v[2]};
}

// ODE calls abort() after its error and debug handlers return, so these never return: the
// exception unwinds through ODE (built as C++ with unwind tables) to the step that failed,
// whose world is then discarded.
[[noreturn]] void throw_ode_failure(int number, const char* message, va_list args) {
  char text[512];
  std::vsnprintf(text, sizeof text, message, args);
  throw OdeFailure("ODE error " + std::to_string(number) + ": " + text);
}

// ODE reports a failed constraint solve (its LCP, d_ERR_LCP) as a message and goes on with the
// remaining constraint forces of that step set to zero: joints come apart for a step, an
// artefact a flight must not keep (evolution would find it). It ends the flight as the errors
// above do. Other messages are printed as ODE prints them.
void on_ode_message(int number, const char* message, va_list args) {
  char text[512];
  std::vsnprintf(text, sizeof text, message, args);
  if (number == d_ERR_LCP) throw OdeFailure("ODE message " + std::to_string(number) + ": " + text);
  std::fprintf(stderr, "ODE Message %d: %s\n", number, text);
}

void ensure_ode_ready() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetErrorHandler(throw_ode_failure);
    dSetDebugHandler(throw_ode_failure);
    dSetMessageHandler(on_ode_message);
  });
  thread_local bool thread_ready = false;
  if (!thread_ready) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    thread_ready = true;
  }
}

// Mass of a capsule in the body frame: ODE's capsules lie along their local z axis, so the
// inertia is built along z and rotated onto the capsule's direction. The one place the
// creature frame meets ODE's capsule convention.
void add_capsule_mass(dMass& total, const Capsule& c, double density) {
  const Vec3 axis = c.end - c.start;
  const double length = axis.norm();
  dMass part;
  dMassSetCapsule(&part, density, 3, c.radius, length);
  if (length > 0.0) {
    const Vec3 z = axis / length;
    const Quat q = Quat::FromTwoVectors(Vec3::UnitZ(), z);
    const Mat3 R = q.toRotationMatrix();
    dMatrix3 Rode = {R(0, 0), R(0, 1), R(0, 2), 0,       R(1, 0), R(1, 1),
                     R(1, 2), 0,       R(2, 0), R(2, 1), R(2, 2), 0};
    dMassRotate(&part, Rode);
  }
  const Vec3 centre = 0.5 * (c.start + c.end);
  dMassTranslate(&part, centre.x(), centre.y(), centre.z());
  dMassAdd(&total, &part);
}

}  // namespace

OdeWorld::OdeWorld(const CreatureModel& model, const SimOptions& options, const Vec3& origin,
                   const Vec3& velocity)
    : model_(model), stepper_(options.stepper) {
  ensure_ode_ready();
  world_ = dWorldCreate();
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_),
                                       threading_);
  dWorldSetGravity(world_, 0, 0, options.gravity ? -kGravity : 0.0);
  dWorldSetQuickStepNumIterations(world_, options.quick_iterations);
  dWorldSetAutoDisableFlag(world_, 0);
  // Before the joints: their stops take the world's ERP when created.
  const StepTerms terms = options.resolved_terms();
  dWorldSetERP(world_, terms.erp);
  project_joints_ = terms.project_joints;

  // A banked launch turns the whole neutral pose about the forward axis through the origin;
  // a level one (the default) places it as developed, bit for bit.
  const bool banked = options.start_bank_deg != 0.0;
  const Quat bank(Eigen::AngleAxisd(deg_to_rad(options.start_bank_deg), Vec3::UnitX()));
  auto place = [&](const Vec3& v) { return banked ? Vec3(bank * v) : v; };
  for (const BodyModel& b : model.bodies) {
    dBodyID id = dBodyCreate(world_);
    dMass mass;
    dMassSetZero(&mass);
    for (const Capsule& c : b.capsules) add_capsule_mass(mass, c, kBodyDensity);
    // The capsules are placed about the body's centre of mass, so mass.c is ~0; remove the
    // rounding so ODE's check that the centre of mass sits at the body origin holds.
    dMassTranslate(&mass, -mass.c[0], -mass.c[1], -mass.c[2]);
    dBodySetMass(id, &mass);
    const Vec3 p = origin + place(b.com);
    dBodySetPosition(id, p.x(), p.y(), p.z());
    if (banked) {
      const dQuaternion q = {bank.w(), bank.x(), bank.y(), bank.z()};
      dBodySetQuaternion(id, q);
    }
    dBodySetLinearVel(id, velocity.x(), velocity.y(), velocity.z());
    if (terms.finite_rotation) dBodySetFiniteRotationMode(id, 1);
    if (!terms.gyroscopic) dBodySetGyroscopicMode(id, 0);
    bodies_.push_back(id);
  }

  feedback_.resize(model.joints.size());
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    const JointModel& j = model.joints[i];
    const Vec3 anchor = origin + place(j.anchor);
    const Vec3 sweep_axis = place(j.sweep_axis), dihedral_axis = place(j.dihedral_axis);
    dJointID id = nullptr;
    // Body 1 is the segment, body 2 its parent: angles are the segment's rotation.
    if (j.type == JointType::kBoth) {
      id = dJointCreateUniversal(world_, nullptr);
      dJointAttach(id, bodies_[j.child], bodies_[j.parent]);
      dJointSetUniversalAnchor(id, anchor.x(), anchor.y(), anchor.z());
      // Axis 1 is fixed in the segment (the wing-plane normal turns with the flap), axis 2 in
      // the parent (the parent's axis).
      dJointSetUniversalAxis1(id, sweep_axis.x(), sweep_axis.y(), sweep_axis.z());
      dJointSetUniversalAxis2(id, dihedral_axis.x(), dihedral_axis.y(), dihedral_axis.z());
      const Range s = model.dofs[j.sweep_dof].limits, d = model.dofs[j.dihedral_dof].limits;
      dJointSetUniversalParam(id, dParamLoStop, s.lo);
      dJointSetUniversalParam(id, dParamHiStop, s.hi);
      dJointSetUniversalParam(id, dParamLoStop2, d.lo);
      dJointSetUniversalParam(id, dParamHiStop2, d.hi);
    } else {
      id = dJointCreateHinge(world_, nullptr);
      dJointAttach(id, bodies_[j.child], bodies_[j.parent]);
      dJointSetHingeAnchor(id, anchor.x(), anchor.y(), anchor.z());
      const bool dihedral = j.type == JointType::kDihedral;
      const Vec3 axis = dihedral ? dihedral_axis : sweep_axis;
      dJointSetHingeAxis(id, axis.x(), axis.y(), axis.z());
      const Range lim = model.dofs[dihedral ? j.dihedral_dof : j.sweep_dof].limits;
      dJointSetHingeParam(id, dParamLoStop, lim.lo);
      dJointSetHingeParam(id, dParamHiStop, lim.hi);
    }
    dJointSetFeedback(id, &feedback_[i]);
    joints_.push_back(id);
  }
}

OdeWorld::~OdeWorld() {
  // A world whose step failed is destroyed, bodies and joints with it (ASan finds no error in
  // doing so), but its threading implementation stays: ODE's destructor asserts on the job
  // list the failed step left (m_job_list == NULL), and an assertion in a destructor ends the
  // process. That and the step's memory arena, about 200 KB per failure, are the leak that
  // tools/sanitizers/lsan.supp names.
  if (broken_) {
    try {
      dWorldDestroy(world_);
    } catch (const OdeFailure&) {
    }
    return;
  }
  if (world_ != nullptr) dWorldDestroy(world_);
  if (threading_ != nullptr) dThreadingFreeImplementation(threading_);
}

BodyKinematics OdeWorld::kinematics(int body) const {
  const dBodyID id = bodies_[body];
  BodyKinematics k;
  k.position = to_vec(dBodyGetPosition(id));
  const dReal* q = dBodyGetQuaternion(id);
  k.orientation = Quat(q[0], q[1], q[2], q[3]);
  const dReal* R = dBodyGetRotation(id);  // row-major 3x4
  k.rotation << R[0], R[1], R[2], R[4], R[5], R[6], R[8], R[9], R[10];
  k.velocity = to_vec(dBodyGetLinearVel(id));
  k.angular_velocity = to_vec(dBodyGetAngularVel(id));
  return k;
}

void OdeWorld::add_force(int body, const Vec3& f) {
  dBodyAddForce(bodies_[body], f.x(), f.y(), f.z());
}

void OdeWorld::add_torque(int body, const Vec3& t) {
  dBodyAddTorque(bodies_[body], t.x(), t.y(), t.z());
}

double OdeWorld::dof_angle(const DofModel& dof) const {
  const JointModel& j = model_.joints[dof.joint];
  const dJointID id = joints_[dof.joint];
  if (j.type == JointType::kBoth) {
    return dof.kind == DofKind::kSweep ? dJointGetUniversalAngle1(id)
                                       : dJointGetUniversalAngle2(id);
  }
  return dJointGetHingeAngle(id);
}

void OdeWorld::set_motor(const DofModel& dof, double velocity, double max_torque) {
  const JointModel& j = model_.joints[dof.joint];
  const dJointID id = joints_[dof.joint];
  if (j.type == JointType::kBoth) {
    const bool first = dof.kind == DofKind::kSweep;
    dJointSetUniversalParam(id, first ? dParamVel : dParamVel2, velocity);
    dJointSetUniversalParam(id, first ? dParamFMax : dParamFMax2, max_torque);
  } else {
    dJointSetHingeParam(id, dParamVel, velocity);
    dJointSetHingeParam(id, dParamFMax, max_torque);
  }
}

Vec3 OdeWorld::dof_axis(const DofModel& dof) const {
  const JointModel& j = model_.joints[dof.joint];
  const dJointID id = joints_[dof.joint];
  dVector3 a;
  if (j.type == JointType::kBoth) {
    if (dof.kind == DofKind::kSweep) {
      dJointGetUniversalAxis1(id, a);
    } else {
      dJointGetUniversalAxis2(id, a);
    }
  } else {
    dJointGetHingeAxis(id, a);
  }
  return to_vec(a);
}

Vec3 OdeWorld::joint_anchor(int joint) const {
  dVector3 a;
  // The anchor as seen from body 1 (the segment), the body whose feedback we read.
  if (model_.joints[joint].type == JointType::kBoth) {
    dJointGetUniversalAnchor(joints_[joint], a);
  } else {
    dJointGetHingeAnchor(joints_[joint], a);
  }
  return to_vec(a);
}

double OdeWorld::dof_torque(const DofModel& dof) const {
  const JointModel& j = model_.joints[dof.joint];
  const dJointFeedback& fb = feedback_[dof.joint];
  const Vec3 p1 = to_vec(dBodyGetPosition(bodies_[j.child]));
  const Vec3 t1 = to_vec(fb.t1), f1 = to_vec(fb.f1);
  return dof_axis(dof).dot(t1 + (p1 - joint_anchor(dof.joint)).cross(f1));
}

void OdeWorld::step(double dt) {
  try {
    if (stepper_ == Stepper::kQuickStep) {
      dWorldQuickStep(world_, dt);
    } else {
      dWorldStep(world_, dt);
    }
  } catch (const OdeFailure&) {
    broken_ = true;
    throw;
  }
  if (!project_joints_) return;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    dVector3 a1, a2;  // the anchor as the segment (body 1) and as its parent (body 2) see it
    if (model_.joints[i].type == JointType::kBoth) {
      dJointGetUniversalAnchor(joints_[i], a1);
      dJointGetUniversalAnchor2(joints_[i], a2);
    } else {
      dJointGetHingeAnchor(joints_[i], a1);
      dJointGetHingeAnchor2(joints_[i], a2);
    }
    const dBodyID child = bodies_[model_.joints[i].child];
    const dReal* p = dBodyGetPosition(child);
    dBodySetPosition(child, p[0] + a2[0] - a1[0], p[1] + a2[1] - a1[1], p[2] + a2[2] - a1[2]);
  }
}

}  // namespace flyer
