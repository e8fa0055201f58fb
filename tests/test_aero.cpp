#include <gtest/gtest.h>

#include <cmath>

#include "model/aero_coefficients.h"
#include "sim/aero_forces.h"

namespace flyer {
namespace {

TEST(LiftCurve, ZeroLiftAtMinusFourDegrees) {
  for (double ar : {1.0, 4.0, 7.25, 12.0, 20.0}) {
    const LiftDragCurves c(ar);
    EXPECT_NEAR(c.at(deg_to_rad(-4.0)).cl, 0.0, 1e-12) << "AR " << ar;
  }
}

TEST(LiftCurve, SlopeAtZeroLiftIsFiniteWingTheory) {
  for (double ar : {1.0, 4.0, 7.25, 20.0}) {
    const LiftDragCurves c(ar);
    const double h = 1e-6, a0 = deg_to_rad(-4.0);
    const double slope = (c.at(a0 + h).cl - c.at(a0 - h).cl) / (2 * h);
    EXPECT_NEAR(slope, 2 * kPi * ar / (ar + 2), 1e-6) << "AR " << ar;
  }
}

TEST(LiftCurve, MaximumIsOnePointSixAtAspectRatioSevenPointTwoFive) {
  const LiftDragCurves c(7.25);
  EXPECT_DOUBLE_EQ(c.cl_max(), 1.6);
  double best = 0.0;
  for (int i = -3600; i <= 3600; ++i) best = std::max(best, c.at(deg_to_rad(0.05 * i)).cl);
  EXPECT_NEAR(best, 1.6, 1e-3);
  EXPECT_NEAR(c.at(c.stall_angle_positive()).cl, 1.6, 1e-12);
  EXPECT_NEAR(c.at(c.stall_angle_negative()).cl, -1.6, 1e-12);
}

TEST(LiftCurve, MaximumScalesWithAspectRatioWithinClamp) {
  EXPECT_DOUBLE_EQ(LiftDragCurves(3.625).cl_max(), 0.8);
  EXPECT_DOUBLE_EQ(LiftDragCurves(1.0).cl_max(), 0.6);   // 0.22 clamped up
  EXPECT_DOUBLE_EQ(LiftDragCurves(20.0).cl_max(), 2.0);  // 4.4 clamped down
}

TEST(LiftCurve, NoLiftBroadsideAndDragIsTwo) {
  for (double ar : {1.0, 7.25, 20.0}) {
    const LiftDragCurves c(ar);
    EXPECT_NEAR(c.at(kPi / 2).cl, 0.0, 1e-12);
    EXPECT_NEAR(c.at(-kPi / 2).cl, 0.0, 1e-12);
    EXPECT_NEAR(c.at(kPi / 2).cd, 2.0, 1e-12);
    EXPECT_NEAR(c.at(-kPi / 2).cd, 2.0, 1e-12);
  }
}

TEST(DragCurve, InducedDragInAttachedRange) {
  const LiftDragCurves c(6.0);
  const LiftDrag at5 = c.at(deg_to_rad(5.0));
  EXPECT_NEAR(at5.cd, 0.1 + at5.cl * at5.cl / (kPi * 6.0), 1e-12);
}

TEST(Curves, ContinuousAndDragNeverBelowProfileDrag) {
  for (double ar : {0.5, 1.0, 3.0, 7.25, 12.0, 20.0, 40.0}) {
    const LiftDragCurves c(ar);
    LiftDrag prev = c.at(-kPi);
    const int n = 720000;  // 0.0005 degree steps
    double worst_cl = 0, worst_cd = 0;
    for (int i = 1; i <= n; ++i) {
      const double a = -kPi + 2 * kPi * i / n;
      const LiftDrag now = c.at(a);
      EXPECT_GE(now.cd, 0.1 - 1e-12);
      worst_cl = std::max(worst_cl, std::abs(now.cl - prev.cl));
      worst_cd = std::max(worst_cd, std::abs(now.cd - prev.cd));
      prev = now;
    }
    // The steepest slope is the attached-flow one (< 2 pi per rad): a jump would show as more.
    const double step = 2 * kPi / n;
    EXPECT_LT(worst_cl, 2 * kPi * step * 1.01) << "AR " << ar;
    EXPECT_LT(worst_cd, 4 * kPi * step) << "AR " << ar;
  }
}

TEST(PatchForce, LevelPatchInUniformStreamGetsHalfRhoCSV2) {
  // Patch with normal +z, chord +x, moving forward at 10 m/s and sinking at 1 m/s.
  const Vec3 n(0, 0, 1), c(1, 0, 0);
  const Vec3 air(-10, 0, 1);  // air seen by the patch
  const double area = 0.2;
  const LiftDragCurves curves(6.0);
  const PatchAero a = patch_force(air, n, c, area, curves);
  EXPECT_NEAR(a.alpha, std::atan2(1.0, 10.0), 1e-12);
  const LiftDrag k = curves.at(a.alpha);
  const double q = 0.5 * kAirDensity * area * air.squaredNorm();
  const Vec3 d = air.normalized();
  const double drag = a.force.dot(d);
  const Vec3 lift_vec = a.force - drag * d;
  EXPECT_NEAR(drag, q * k.cd, 1e-9);
  EXPECT_NEAR(lift_vec.norm(), q * k.cl, 1e-9);
  EXPECT_NEAR(lift_vec.dot(air), 0.0, 1e-9);  // perpendicular to the stream
  EXPECT_GT(lift_vec.z(), 0.0);               // upward
}

TEST(PatchForce, SpanwiseFlowIsIgnored) {
  const Vec3 n(0, 0, 1), c(1, 0, 0);
  const LiftDragCurves curves(6.0);
  const PatchAero a = patch_force(Vec3(-10, 0, 1), n, c, 0.2, curves);
  const PatchAero b = patch_force(Vec3(-10, 7, 1), n, c, 0.2, curves);
  EXPECT_NEAR((a.force - b.force).norm(), 0.0, 1e-12);
}

TEST(PatchForce, NoLiftAtZeroLiftAngle) {
  const Vec3 n(0, 0, 1), c(1, 0, 0);
  const double a0 = deg_to_rad(-4.0);
  const Vec3 air = 10.0 * Vec3(-std::cos(a0), 0, std::sin(a0));
  const PatchAero p = patch_force(air, n, c, 0.1, LiftDragCurves(5.0));
  EXPECT_NEAR(p.alpha, a0, 1e-12);
  const Vec3 d = air.normalized();
  EXPECT_NEAR((p.force - p.force.dot(d) * d).norm(), 0.0, 1e-9);
}

TEST(BodyDrag, MatchesEquationEightAtSeveralAngles) {
  const double R = 0.05, L = 0.4, v = 12.0;
  for (double theta_deg : {0.0, 15.0, 45.0, 90.0}) {
    const double th = deg_to_rad(theta_deg);
    const Vec3 vel = v * Vec3(std::cos(th), 0, std::sin(th));
    const Vec3 f = body_drag(vel, Vec3::UnitX(), R, L);
    const double expected =
        0.5 * kAirDensity * 0.1 * (2 * R * L * std::sin(th) + kPi * R * R) * v * v;
    EXPECT_NEAR(f.norm(), expected, 1e-12) << theta_deg;
    EXPECT_NEAR(f.normalized().dot(vel.normalized()), -1.0, 1e-12);
  }
}

}  // namespace
}  // namespace flyer
