// Angle helpers: wrapping to (-pi, pi] and unit conversion.
#include <gtest/gtest.h>

#include "auv/common/angles.hpp"

using auv::kPi;

TEST(WrapPi, KeepsAnglesInsideTheInterval) {
  EXPECT_DOUBLE_EQ(auv::wrap_pi(0.0), 0.0);
  EXPECT_DOUBLE_EQ(auv::wrap_pi(1.0), 1.0);
  EXPECT_DOUBLE_EQ(auv::wrap_pi(-1.0), -1.0);
}

TEST(WrapPi, PlusPiStaysAndMinusPiBecomesPlusPi) {
  // The interval is half-open: (-pi, pi]. Both ends of a half-turn are the same heading.
  EXPECT_DOUBLE_EQ(auv::wrap_pi(kPi), kPi);
  EXPECT_DOUBLE_EQ(auv::wrap_pi(-kPi), kPi);
  EXPECT_DOUBLE_EQ(auv::wrap_pi(3 * kPi), kPi);
  EXPECT_DOUBLE_EQ(auv::wrap_pi(-3 * kPi), kPi);
}

TEST(WrapPi, FoldsWholeTurns) {
  EXPECT_NEAR(auv::wrap_pi(2 * kPi + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(auv::wrap_pi(-2 * kPi - 0.5), -0.5, 1e-12);
  EXPECT_NEAR(auv::wrap_pi(1.5 * kPi), -0.5 * kPi, 1e-12);
  EXPECT_NEAR(auv::wrap_pi(-1.5 * kPi), 0.5 * kPi, 1e-12);
  EXPECT_NEAR(auv::wrap_pi(100.0), 100.0 - 32 * kPi, 1e-12);
}

TEST(WrapPi, JustInsideTheEndsStaysPut) {
  const double eps = 1e-9;
  EXPECT_NEAR(auv::wrap_pi(kPi - eps), kPi - eps, 1e-15);
  EXPECT_NEAR(auv::wrap_pi(-kPi + eps), -kPi + eps, 1e-15);
  EXPECT_NEAR(auv::wrap_pi(kPi + eps), -kPi + eps, 1e-12);
}

TEST(AngleDiff, TakesTheShortWayAcrossPlusMinusPi) {
  // 179 deg vs -179 deg: 2 degrees apart, not 358.
  EXPECT_NEAR(auv::angle_diff(auv::deg2rad(179), auv::deg2rad(-179)), auv::deg2rad(-2), 1e-12);
  EXPECT_NEAR(auv::angle_diff(auv::deg2rad(-179), auv::deg2rad(179)), auv::deg2rad(2), 1e-12);
}

TEST(Units, DegreesAndRadiansRoundTrip) {
  EXPECT_DOUBLE_EQ(auv::deg2rad(180.0), kPi);
  EXPECT_DOUBLE_EQ(auv::rad2deg(kPi / 2), 90.0);
  EXPECT_NEAR(auv::rad2deg(auv::deg2rad(25.0)), 25.0, 1e-12);
}
