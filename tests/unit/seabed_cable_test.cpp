// The seabed cable (plant.target.kind cable): the polyline's closest point and look-ahead across a
// bend and at its ends, and the sonar: range limit, no echo past the end, missed pings, noise.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "auv/common/angles.hpp"
#include "auv/common/mission_config.hpp"
#include "plant_logic.hpp"
#include "seabed_cable.hpp"

using namespace auv;
using namespace auv::plant;

namespace {

const std::string kRepo = AUV_SOURCE_DIR;

// 100 m along +x, then a 90 deg bend to starboard (+y), 100 m.
CablePolyline elbow() { return CablePolyline({{0, 0}, {100, 0}, {100, 100}}); }

TargetParams sonar_params() {
  TargetParams p;
  p.enabled = true;
  p.kind = TargetKind::kCable;
  p.cable = {{0, 0}, {100, 0}, {100, 100}};
  p.sonar_range_m = 60;
  p.lookahead_m = 20;
  p.echo_noise_m = 0;
  p.miss_probability = 0;
  p.seed = 5;
  return p;
}

}  // namespace

TEST(CablePolyline, LengthIsTheSumOfTheSegments) {
  EXPECT_DOUBLE_EQ(elbow().length(), 200.0);
  EXPECT_NEAR(CablePolyline({{0, 0}, {3, 4}, {3, 10}}).length(), 11.0, 1e-12);
}

TEST(CablePolyline, RejectsFewerThanTwoPointsAndZeroLengthSegments) {
  EXPECT_THROW(CablePolyline({{1, 1}}), std::invalid_argument);
  EXPECT_THROW(CablePolyline({{0, 0}, {5, 5}, {5, 5}}), std::invalid_argument);
}

TEST(CablePolyline, ClosestPointOnEachLegAndAtTheEnds) {
  const CablePolyline c = elbow();
  // Beside the first leg, to port (-y): the foot of the perpendicular.
  CablePosition p = c.closest(40, -7);
  EXPECT_NEAR(p.s, 40, 1e-12);
  EXPECT_NEAR(p.x, 40, 1e-12);
  EXPECT_NEAR(p.y, 0, 1e-12);
  EXPECT_NEAR(p.distance, 7, 1e-12);
  // Beside the second leg: arc length continues past the bend.
  p = c.closest(112, 30);
  EXPECT_NEAR(p.s, 130, 1e-12);
  EXPECT_NEAR(p.distance, 12, 1e-12);
  // Behind the start and past the end: the end points themselves.
  p = c.closest(-30, 40);
  EXPECT_NEAR(p.s, 0, 1e-12);
  EXPECT_NEAR(p.distance, 50, 1e-12);
  p = c.closest(100, 130);
  EXPECT_NEAR(p.s, 200, 1e-12);
  EXPECT_NEAR(p.distance, 30, 1e-12);
}

TEST(CablePolyline, ClosestPointAroundTheOutsideOfABendIsTheCorner) {
  // Outside the bend (north-west of the corner at (100, 0)) every point of a quarter circle is
  // closest to the corner itself.
  const CablePolyline c = elbow();
  for (double a_deg : {-80.0, -45.0, -10.0}) {
    const double a = deg2rad(a_deg);
    const CablePosition p = c.closest(100 + 15 * std::cos(a), 15 * std::sin(a));
    EXPECT_NEAR(p.s, 100, 1e-9) << a_deg;
    EXPECT_NEAR(p.distance, 15, 1e-9) << a_deg;
  }
}

TEST(CablePolyline, InsideABendTheClosestPointJumpsAtTheBisector) {
  // Inside the bend, 10 m from both legs at the bisector: just before it the first leg is nearer,
  // just after it the second; exactly on it the tie goes to the first leg.
  const CablePolyline c = elbow();
  EXPECT_NEAR(c.closest(89.0, 10.0).s, 89.0, 1e-12);
  EXPECT_NEAR(c.closest(90.0, 11.0).s, 111.0, 1e-12);
  EXPECT_NEAR(c.closest(90.0, 10.0).s, 90.0, 1e-12);
}

TEST(CablePolyline, PointAlongTheCableAcrossTheBend) {
  const CablePolyline c = elbow();
  auto p = c.at(0);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 0, 1e-12);
  p = c.at(100);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 100, 1e-12);
  EXPECT_NEAR(p->y, 0, 1e-12);
  p = c.at(125);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 100, 1e-12);
  EXPECT_NEAR(p->y, 25, 1e-12);
  p = c.at(200);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->y, 100, 1e-12);
  EXPECT_FALSE(c.at(200.001));
  EXPECT_FALSE(c.at(-0.001));
}

TEST(CableSonar, EchoIsTheLookaheadPointAlongTheCableFromTheVehicle) {
  CableSonar sonar(sonar_params());
  // 10 m beside the first leg at x = 30: the echo 20 m further along, at (50, 0).
  Contact c = sonar.ping(0, 30, 10, 30, 10);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.x, 50, 1e-12);
  EXPECT_NEAR(c.y, 0, 1e-12);
  EXPECT_NEAR(c.range, std::hypot(20, 10), 1e-12);
  EXPECT_NEAR(c.bearing, std::atan2(-10, 20), 1e-12);
  // 5 m before the bend the look-ahead runs round it: 15 m up the second leg.
  c = sonar.ping(1, 95, -3, 95, -3);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.x, 100, 1e-12);
  EXPECT_NEAR(c.y, 15, 1e-12);
}

TEST(CableSonar, TheEchoDoesNotRunAwayFromTheVehicle) {
  // Whatever the time, the echo depends on where the vehicle is, not on how long it has flown: a
  // vehicle standing still (or held back by a current) keeps the same echo.
  CableSonar sonar(sonar_params());
  for (std::uint64_t k = 0; k < 50; ++k) {
    const Contact c = sonar.ping(k, 30, 10, 30, 10);
    ASSERT_TRUE(c.valid);
    EXPECT_DOUBLE_EQ(c.x, 50);
  }
}

TEST(CableSonar, NoEchoBeyondTheSonarRange) {
  CableSonar sonar(sonar_params());
  // Range 60 m. From (30, 55) the echo (50, 0) is 58.5 m away; from (30, 58), 61.4 m.
  EXPECT_TRUE(sonar.ping(0, 30, 55, 30, 55).valid);
  EXPECT_FALSE(sonar.ping(1, 30, 58, 30, 58).valid);
  const Contact far = sonar.ping(2, 20, 75, 20, 75);  // closest (20, 0): echo (40, 0), 77.6 m away
  EXPECT_FALSE(far.valid);
  // An invalid contact carries the last echo, as the fleeing point's does.
  EXPECT_NEAR(far.x, 50, 1e-12);
  EXPECT_NEAR(far.y, 0, 1e-12);
  EXPECT_NEAR(far.range, std::hypot(30, 75), 1e-12);
}

TEST(CableSonar, NoEchoBeyondTheCablesEnd) {
  CableSonar sonar(sonar_params());
  EXPECT_TRUE(sonar.ping(0, 110, 75, 110, 75).valid);     // closest s = 175, echo at s = 195
  EXPECT_FALSE(sonar.ping(1, 110, 85, 110, 85).valid);    // the echo would be at s = 205
  EXPECT_FALSE(sonar.ping(2, 100, 250, 100, 250).valid);  // past the end altogether
}

TEST(CableSonar, TheEchoCarriesTheNavigationError) {
  // The sonar measures the echo relative to the vehicle: a navigation 3 m off in x puts the echo
  // 3 m off too, so the offset from it is the true one.
  CableSonar sonar(sonar_params());
  const Contact c = sonar.ping(0, 30, 10, 33, 10);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.x, 53, 1e-12);
  EXPECT_NEAR(c.range, std::hypot(20, 10), 1e-12);
}

TEST(CableSonar, MissedPingRateMatchesTheProbability) {
  TargetParams p = sonar_params();
  p.miss_probability = 0.1;
  CableSonar sonar(p);
  const int n = 20000;
  int missed = 0;
  for (int k = 0; k < n; ++k) missed += sonar.ping(static_cast<std::uint64_t>(k), 30, 10, 30, 10).valid ? 0 : 1;
  // Binomial(20000, 0.1): mean 2000, sd 42; +-5 sd.
  EXPECT_GT(missed, 1790);
  EXPECT_LT(missed, 2210);
}

TEST(CableSonar, NoMissedPingsAtProbabilityZeroAndTheSameSeedRepeats) {
  CableSonar a(sonar_params()), b(sonar_params());
  TargetParams noisy = sonar_params();
  noisy.echo_noise_m = 1;
  noisy.miss_probability = 0.3;
  CableSonar c(noisy), d(noisy);
  for (std::uint64_t k = 0; k < 500; ++k) {
    EXPECT_TRUE(a.ping(k, 30, 10, 30, 10).valid);
    const Contact x = c.ping(k, 30, 10, 30, 10), y = d.ping(k, 30, 10, 30, 10);
    EXPECT_EQ(x.valid, y.valid);
    EXPECT_DOUBLE_EQ(x.x, y.x);
    EXPECT_DOUBLE_EQ(x.y, y.y);
  }
  // Asking again for a tick already pinged (the plant re-sends tick 0) gives the same contact.
  const Contact first = c.ping(7, 30, 10, 30, 10), again = c.ping(7, 30, 10, 30, 10);
  EXPECT_EQ(first.valid, again.valid);
  EXPECT_DOUBLE_EQ(first.x, again.x);
}

TEST(CableSonar, EchoNoiseHasTheConfiguredStandardDeviation) {
  TargetParams p = sonar_params();
  p.echo_noise_m = 0.5;
  CableSonar sonar(p);
  const int n = 20000;
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (int k = 0; k < n; ++k) {
    const Contact c = sonar.ping(static_cast<std::uint64_t>(k), 30, 10, 30, 10);
    ASSERT_TRUE(c.valid);
    const double ex = c.x - 50, ey = c.y;
    sx += ex;
    sy += ey;
    sxx += ex * ex;
    syy += ey * ey;
    sxy += ex * ey;
  }
  const double mx = sx / n, my = sy / n;
  // Mean: sd 0.5 / sqrt(20000) = 0.0035; std within 3 % (its sd is 0.5 %); x and y uncorrelated.
  EXPECT_NEAR(mx, 0, 0.02);
  EXPECT_NEAR(my, 0, 0.02);
  EXPECT_NEAR(std::sqrt(sxx / n - mx * mx), 0.5, 0.015);
  EXPECT_NEAR(std::sqrt(syy / n - my * my), 0.5, 0.015);
  EXPECT_NEAR((sxy / n - mx * my) / 0.25, 0, 0.05);
}

TEST(PlantLogic, ACableMissionPublishesTheSonarsEcho) {
  const MissionConfig m = load_mission(kRepo + "/config/missions/cable_bends.yaml");
  ASSERT_EQ(m.plant.target.kind, TargetKind::kCable);
  PlantLogic plant(m, 0.75);
  // The vehicle starts at (0, 100), 100 m beside the first leg: the echo 20 m along it.
  msg::TargetContact c = plant.contact();
  for (std::uint64_t k = 0; !c.valid() && k < 20; ++k) {
    plant.advance(nullptr);
    c = plant.contact();
  }
  ASSERT_TRUE(c.valid());
  const double x = plant.simulator().truth().x;
  EXPECT_NEAR(c.x(), x + m.plant.target.lookahead_m, 5 * m.plant.target.echo_noise_m + 1e-9);
  EXPECT_NEAR(c.y(), 0, 5 * m.plant.target.echo_noise_m + 1e-9);
}
