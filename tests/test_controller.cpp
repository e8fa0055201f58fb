#include <gtest/gtest.h>

#include <cmath>

#include "core/math.h"
#include "model/controller.h"

namespace flyer {
namespace {

const ControlPoints kPoints = {{0.6, 0.7}, {-0.4, 0.1}, {0.2, 0.45}};

TEST(Controller, PassesThroughItsControlPoints) {
  const Controller c(kPoints);
  for (const auto& p : kPoints) EXPECT_NEAR(c.value(p.phase), p.u, 1e-12);
}

TEST(Controller, IsPeriodic) {
  const Controller c(kPoints);
  for (double x = 0.0; x < 1.0; x += 0.013) {
    EXPECT_NEAR(c.value(x), c.value(x + 1.0), 1e-12);
    EXPECT_NEAR(c.value(x), c.value(x + 7.0), 1e-12);
    EXPECT_NEAR(c.value(x), c.value(x - 3.0), 1e-12);
  }
}

TEST(Controller, FollowsEquationOneBetweenPoints) {
  const Controller c(kPoints);
  // Between (-0.4, 0.1) and (0.2, 0.45), at a third of the way.
  const double t = 0.1 + (0.45 - 0.1) / 3.0;
  const double expected = 0.5 * (-0.4 + 0.2) + 0.5 * (-0.4 - 0.2) * std::cos(kPi / 3.0);
  EXPECT_NEAR(c.value(t), expected, 1e-12);
  // The wrapping span from (0.6, 0.7) to (-0.4, 1.1), halfway (phase 0.9).
  EXPECT_NEAR(c.value(0.9), 0.1, 1e-12);
}

TEST(Controller, HasContinuousFirstDerivative) {
  const Controller c(kPoints);
  const double h = 1e-7;
  for (const auto& p : kPoints) {
    // At each control point the slope is zero from both sides, so dU/dt is continuous.
    EXPECT_NEAR(c.slope(p.phase), 0.0, 1e-9);
    const double left = (c.value(p.phase) - c.value(p.phase - h)) / h;
    const double right = (c.value(p.phase + h) - c.value(p.phase)) / h;
    EXPECT_NEAR(left, right, 1e-4);
  }
  // And the numeric slope matches the analytic one everywhere.
  for (double x = 0.003; x < 1.0; x += 0.01) {
    const double numeric = (c.value(x + h) - c.value(x - h)) / (2 * h);
    EXPECT_NEAR(numeric, c.slope(x), 1e-5) << x;
  }
}

TEST(Controller, OnePointIsConstant) {
  const Controller c({{0.3, 0.4}});
  for (double x = 0.0; x < 2.0; x += 0.1) EXPECT_DOUBLE_EQ(c.value(x), 0.3);
}

TEST(PhaseDistance, MeasuredAroundTheCycle) {
  EXPECT_NEAR(phase_distance(0.95, 0.02), 0.07, 1e-12);
  EXPECT_NEAR(phase_distance(0.1, 0.4), 0.3, 1e-12);
  EXPECT_NEAR(phase_distance(0.0, 0.5), 0.5, 1e-12);
}

}  // namespace
}  // namespace flyer
