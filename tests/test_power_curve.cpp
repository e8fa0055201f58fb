#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "model/power_curve.h"

namespace flyer {
namespace {

TEST(PowerCurve, ConstantKIs3Point0246) {
  EXPECT_NEAR(power_curve_constant(), 3.0246, 5e-5);
}

TEST(PowerCurve, EveryBirdOfPennycuickWithinOnePercent) {
  std::ifstream in(FLYER_TEST_DATA "/birds_pennycuick.csv");
  ASSERT_TRUE(in.good());
  std::string line;
  std::getline(in, line);  // header
  int birds = 0;
  double worst = 0.0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string name, field;
    std::getline(ss, name, ',');
    std::vector<double> v;
    while (std::getline(ss, field, ',')) v.push_back(std::stod(field));
    const double vmp_table = v[0], mass = v[2], span = v[3];
    const double sb = 0.00813 * std::pow(mass, 0.666);
    const double vmp = minimum_power_speed(mass, span / 2.0, sb);
    worst = std::max(worst, std::abs(vmp / vmp_table - 1.0));
    EXPECT_NEAR(vmp / vmp_table, 1.0, 0.01) << name;
    ++birds;
  }
  EXPECT_EQ(birds, 52);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(PowerCurve, MinimumOfTheCurveIsAtVmp) {
  const double m = 2.0, b = 0.9, sb = 0.008;
  const double vmp = minimum_power_speed(m, b, sb);
  const double p = power_at(m, b, sb, vmp).total;
  EXPECT_LT(p, power_at(m, b, sb, 0.98 * vmp).total);
  EXPECT_LT(p, power_at(m, b, sb, 1.02 * vmp).total);
}

TEST(PowerCurve, VmcIsWhereTheTangentFromTheOriginTouches) {
  const double m = 2.0, b = 0.9, sb = 0.008;
  const double vmc = maximum_range_speed(m, b, sb);
  // P/V is smallest at V_mc.
  auto ratio = [&](double v) { return power_at(m, b, sb, v).total / v; };
  EXPECT_LT(ratio(vmc), ratio(0.98 * vmc));
  EXPECT_LT(ratio(vmc), ratio(1.02 * vmc));
  EXPECT_NEAR(vmc / minimum_power_speed(m, b, sb), std::pow(3.0, 0.25), 1e-12);
}

TEST(PowerCurve, ObservedSpeedRegression) {
  EXPECT_NEAR(observed_speed_ratio(1.0), 0.9868, 1e-12);
  EXPECT_NEAR(observed_speed_ratio(10.0), 0.9868 - 0.2706, 1e-12);
}

}  // namespace
}  // namespace flyer
