// The MPC core: ZOH discretisation, the Eq. 16 cost, the genetic algorithm of Table 1 in each of its
// variants, and the controller (its seeds, its answers after a restart).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <utility>
#include <vector>

#include "auv/common/angles.hpp"
#include "auv/common/config_reader.hpp"
#include "auv/common/lateral_model.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/random.hpp"
#include "ga_operators.hpp"
#include "ga_optimizer.hpp"
#include "mpc_controller.hpp"
#include "mpc_problem.hpp"
#include "yaw_model.hpp"

using namespace auv;
using namespace auv::mpc;

namespace {
const std::string kRepo = AUV_SOURCE_DIR;

YawModelParams nomoto(double K, double T) {
  YawModelParams m;
  m.a = 0;
  m.b = 1;
  m.c = 0;
  m.d = -1 / T;
  m.e = 0;
  m.f = K / T;
  return m;
}

// exp(M) by its power series, independently of Eigen's Pade-based exp().
Eigen::Matrix3d series_exp(const Eigen::Matrix3d& M) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Identity(), term = Eigen::Matrix3d::Identity();
  for (int n = 1; n < 40; ++n) {
    term = term * M / n;
    sum += term;
  }
  return sum;
}
}  // namespace

TEST(Discretisation, MatchesTheClosedFormNomotoZoh) {
  // vehicle-models.md 2b: psi[k+1] = psi + T(1 - e^(-h/T)) r + K(h - T(1 - e^(-h/T))) delta, ...
  const double K = -0.32801, T = 4.545, h = 0.5;
  const DiscreteYawModel d = discretise_zoh(nomoto(K, T), h);
  const double a = std::exp(-h / T);
  EXPECT_NEAR(d.Ad(0, 0), 1.0, 1e-14);
  EXPECT_NEAR(d.Ad(0, 1), T * (1 - a), 1e-12);
  EXPECT_NEAR(d.Ad(1, 0), 0.0, 1e-14);
  EXPECT_NEAR(d.Ad(1, 1), a, 1e-12);
  EXPECT_NEAR(d.Bd(0), K * (h - T * (1 - a)), 1e-12);
  EXPECT_NEAR(d.Bd(1), K * (1 - a), 1e-12);
  // and the numbers printed in the reference, from the shipped model's d and f. The reference's
  // printed ZOH values agree with its own d only to about 1e-5 (exp(-0.5 * 0.22002) = 0.895825,
  // it prints 0.895833), hence the tolerance; the exact check is the closed form above.
  const YawModelParams file = load_yaw_model(kRepo + "/config/models/nps_auv_u1_5.yaml");
  const DiscreteYawModel s = discretise_zoh(file, h);
  EXPECT_NEAR(s.Ad(0, 1), 0.473481, 1e-5);
  EXPECT_NEAR(s.Ad(1, 1), 0.895833, 1e-5);
  EXPECT_NEAR(s.Bd(0), -0.008699, 1e-5);
  EXPECT_NEAR(s.Bd(1), -0.034168, 1e-5);
}

TEST(Discretisation, MatchesTheMatrixExponentialSeriesForAFullModel) {
  YawModelParams m;
  m.a = -0.05;
  m.b = 0.9;
  m.c = 0.02;
  m.d = -0.3;
  m.e = 0.01;
  m.f = -0.07;
  const double h = 0.5;
  Eigen::Matrix3d aug = Eigen::Matrix3d::Zero();
  aug.topLeftCorner<2, 2>() << m.a, m.b, m.c, m.d;
  aug.topRightCorner<2, 1>() << m.e, m.f;
  const Eigen::Matrix3d ref = series_exp(aug * h);
  const DiscreteYawModel d = discretise_zoh(m, h);
  EXPECT_LT((d.Ad - ref.topLeftCorner<2, 2>()).norm(), 1e-13);
  EXPECT_LT((d.Bd - ref.topRightCorner<2, 1>()).norm(), 1e-13);
}

TEST(YawModelFile, MatchesTheNomotoReductionOfTheVehicle) {
  // config/models/nps_auv_u1_5.yaml says it is the Nomoto reduction of the NPS vehicle at 1.5 m/s.
  const YawModelParams file = load_yaw_model(kRepo + "/config/models/nps_auv_u1_5.yaml");
  const VehicleParams v = load_vehicle(kRepo + "/config/vehicles/nps_auv.yaml");
  const plant::NomotoModel n = plant::nomoto_from_sway_yaw(v, file.speed_mps);
  EXPECT_DOUBLE_EQ(file.a, 0.0);
  EXPECT_DOUBLE_EQ(file.b, 1.0);
  EXPECT_DOUBLE_EQ(file.c, 0.0);
  EXPECT_DOUBLE_EQ(file.e, 0.0);
  EXPECT_NEAR(file.d, -1.0 / n.T, 1e-3 * std::abs(file.d));
  EXPECT_NEAR(file.f, n.K / n.T, 1e-3 * std::abs(file.f));
}

namespace {
MpcProblem problem(double psi, double r, double psi_ref, double u_prev) {
  const DiscreteYawModel d = discretise_zoh(nomoto(-0.32801, 4.545), 0.5);
  return make_problem(d, 5, 3, 1.0, 0.5, deg2rad(25), psi, r, psi_ref, u_prev);
}
}  // namespace

TEST(MpcCost, ZeroWhenOnTheReferenceWithNeutralRudder) {
  const MpcProblem p = problem(0.3, 0.0, 0.3, 0.0);
  const double u[3] = {0, 0, 0};
  EXPECT_DOUBLE_EQ(cost(p, u), 0.0);
}

TEST(MpcCost, IsTheSumOfPredictedErrorsAndMoves) {
  const MpcProblem p = problem(0.1, 0.02, 0.0, 0.05);
  const double u[3] = {0.1, -0.05, 0.2};
  // Hand-rolled prediction: 5 steps, u held at u[2] after the control horizon.
  double psi = 0.1, r = 0.02, j = 0, prev = 0.05;
  for (int i = 0; i < 5; ++i) {
    const double ui = u[std::min(i, 2)];
    if (i < 3) {
      j += 0.5 * (ui - prev) * (ui - prev);
      prev = ui;
    }
    const double np = p.model.Ad(0, 0) * psi + p.model.Ad(0, 1) * r + p.model.Bd(0) * ui;
    r = p.model.Ad(1, 0) * psi + p.model.Ad(1, 1) * r + p.model.Bd(1) * ui;
    psi = np;
    j += psi * psi;
  }
  EXPECT_NEAR(cost(p, u), j, 1e-15);
}

TEST(MpcCost, HeadingErrorIsWrappedAcrossPlusMinusPi) {
  // 179 deg with a reference of -179 deg is 2 degrees off, not 358.
  const MpcProblem wrapped = problem(deg2rad(179), 0, deg2rad(-179), 0);
  const MpcProblem plain = problem(deg2rad(-2), 0, 0, 0);
  const double u[3] = {0, 0, 0};
  EXPECT_NEAR(cost(wrapped, u), cost(plain, u), 1e-12);
}

namespace {
// Every GA variant (encoding x selection x fitness, Gray or not), at the Table 1 numbers.
std::vector<std::pair<std::string, GaParams>> variants() {
  std::vector<std::pair<std::string, GaParams>> out;
  for (const GaEncoding enc : {GaEncoding::kBinary, GaEncoding::kReal})
    for (const bool gray : {false, true}) {
      if (enc == GaEncoding::kReal && gray) continue;
      for (const GaSelection sel : {GaSelection::kRoulette, GaSelection::kSus, GaSelection::kTournament})
        for (const GaFitness fit : {GaFitness::kInverse, GaFitness::kWindow}) {
          if (sel == GaSelection::kTournament && fit == GaFitness::kWindow) continue;
          GaParams p;
          p.encoding = enc;
          p.gray_code = gray;
          p.selection = sel;
          p.fitness = fit;
          std::string name = enc == GaEncoding::kReal ? "real" : gray ? "binary-gray" : "binary";
          if (sel == GaSelection::kTournament) name += " tournament";
          else
            name += std::string(sel == GaSelection::kSus ? " sus" : " roulette") +
                    (fit == GaFitness::kInverse ? " inverse" : " window");
          out.emplace_back(name, p);
        }
    }
  return out;
}
}  // namespace

TEST(GeneticAlgorithm, NeverLeavesTheBounds) {
  for (auto [name, gp] : variants()) {
    gp.mutation_probability = 0.5;  // many mutations and crossovers: every operator gets exercised
    gp.crossover_probability = 0.9;
    const GaOptimizer ga(gp);
    const double umax = deg2rad(25);
    for (std::uint64_t seed = 1; seed <= 100; ++seed) {
      // Large errors push the optimum onto the bounds, where a careless operator would step past them.
      const MpcProblem p = problem(deg2rad(seed % 2 ? 170.0 : -170.0), 0.0, 0.0, 0.0);
      const GaResult r = ga.solve(p, seed, {{1.0, -1.0, 3.0}});  // an out-of-bounds seed individual
      ASSERT_EQ(r.u.size(), 3u) << name;
      for (double u : r.u) {
        EXPECT_LE(u, umax) << name;
        EXPECT_GE(u, -umax) << name;
      }
    }
  }
}

TEST(GeneticAlgorithm, ImprovesTheCostOverTheGenerations) {
  for (const auto& [name, gp] : variants()) {  // Table 1: population 100, 10 generations, 0.05, 0.1
    const GaOptimizer ga(gp);
    int strictly_better = 0;
    for (std::uint64_t seed = 1; seed <= 100; ++seed) {
      const MpcProblem p = problem(deg2rad(20), 0.01, 0.0, deg2rad(-5));
      const GaResult r = ga.solve(p, seed);
      ASSERT_EQ(r.best_cost_per_generation.size(), 11u) << name;  // initial population + 10 generations
      EXPECT_EQ(r.evaluations, 1100) << name;                     // what check_ga_budget counts on
      for (std::size_t g = 1; g < r.best_cost_per_generation.size(); ++g)
        EXPECT_LE(r.best_cost_per_generation[g], r.best_cost_per_generation[g - 1]) << name;  // elitism
      EXPECT_DOUBLE_EQ(r.cost, cost(p, r.u.data())) << name;
      if (r.cost < r.best_cost_per_generation.front()) ++strictly_better;
    }
    // Selection, crossover and mutation must find better moves than the random start in most ticks.
    EXPECT_GE(strictly_better, 80) << name;
  }
}

TEST(GeneticAlgorithm, IsReproducibleFromItsSeed) {
  for (const auto& [name, gp] : variants()) {
    const GaOptimizer ga(gp);
    const MpcProblem p = problem(0.5, 0.0, 0.0, 0.0);
    const GaResult a = ga.solve(p, 42), b = ga.solve(p, 42), c = ga.solve(p, 43);
    EXPECT_EQ(a.u, b.u) << name;
    EXPECT_NE(a.u, c.u) << name;
  }
}

TEST(GeneticAlgorithm, ASeedIsNeverBeatenByTheAnswer) {
  // Elitism: the answer costs no more than any individual of the first generation, seeds included
  // (a binary seed is first rounded to its nearest string).
  for (const auto& [name, gp] : variants()) {
    const GaOptimizer ga(gp);
    ga::GeneCoding coding;
    coding.bits = gp.bits_per_gene;
    coding.gray = gp.gray_code;
    coding.lo = -deg2rad(25);
    coding.hi = deg2rad(25);
    Random rng(3);
    for (int t = 0; t < 50; ++t) {
      const double u_prev = rng.uniform(-0.4, 0.4);
      const MpcProblem p = problem(rng.uniform(-0.3, 0.3), rng.uniform(-0.02, 0.02), 0.0, u_prev);
      const double q = gp.encoding == GaEncoding::kBinary ? coding.decode(coding.encode(u_prev)) : u_prev;
      const double hold[3] = {q, q, q};
      const GaResult r = ga.solve(p, static_cast<std::uint64_t>(t), {{u_prev, u_prev, u_prev}});
      EXPECT_LE(r.cost, cost(p, hold)) << name;
    }
  }
}

TEST(MpcController, SteersTowardsTheReferenceWithTheVehiclesSignConvention) {
  // Heading 30 deg to starboard of the reference: turn to port, which on this vehicle is a
  // positive rudder (K < 0).
  const MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  MpcController c(m.mpc, m.sample_period_s);
  MpcInput in;
  in.psi = deg2rad(30);
  in.psi_ref = 0;
  const MpcOutput out = c.step(in);
  EXPECT_GT(out.delta, deg2rad(5));
  EXPECT_LE(out.delta, deg2rad(25));
}

namespace {
// A stretch of ticks like a flight's: a heading reference stepping and the rudder following.
std::vector<MpcInput> ticks(int count) {
  std::vector<MpcInput> out;
  Random rng(8);
  double psi = 0.2, rudder = 0;
  for (int k = 0; k < count; ++k) {
    MpcInput in;
    in.seq = static_cast<std::uint64_t>(k);
    in.psi = psi;
    in.r = rng.uniform(-0.02, 0.02);
    in.psi_ref = k < count / 2 ? 0.0 : 0.5;
    in.u_prev = rudder;
    out.push_back(in);
    psi += rng.uniform(-0.03, 0.03);
    rudder = std::clamp(rudder + rng.uniform(-0.05, 0.05), -0.43, 0.43);
  }
  return out;
}
}  // namespace

TEST(MpcController, ARestartedControllerGivesTheSameAnswersWithTheShippedGa) {
  // The GA is seeded per tick (Random::mix(seed, seq)) and the shipped first generation uses only
  // what the tick brings (the rudder in place): a controller started at tick 20, as auv_mpc is
  // after a restart, answers every tick as the one that ran from tick 0 (bit for bit).
  const MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  ASSERT_EQ(m.mpc.solver, SolverKind::kGa);
  const std::vector<MpcInput> in = ticks(60);
  MpcController first(m.mpc, m.sample_period_s);
  std::vector<MpcOutput> a;
  for (const MpcInput& t : in) a.push_back(first.step(t));
  MpcController restarted(m.mpc, m.sample_period_s);
  for (std::size_t k = 20; k < in.size(); ++k) {
    const MpcOutput b = restarted.step(in[k]);
    EXPECT_EQ(b.delta, a[k].delta) << "tick " << k;
    EXPECT_EQ(b.sequence, a[k].sequence) << "tick " << k;
  }
  // With the previous plan among the seeds the answers depend on history: the same restart changes them.
  MpcParams warm = m.mpc;
  warm.ga.warm_start = true;
  MpcController warm_first(warm, m.sample_period_s), warm_restarted(warm, m.sample_period_s);
  int differ = 0;
  for (std::size_t k = 0; k < in.size(); ++k) {
    const MpcOutput x = warm_first.step(in[k]);
    if (k >= 20) differ += x.sequence != warm_restarted.step(in[k]).sequence;
  }
  EXPECT_GT(differ, 0);
}

TEST(MpcController, TheRudderInPlaceSeedKeepsASteadyRudderSteady) {
  // On the reference, at rest, with the rudder in place at zero, the optimum is to hold it: with
  // the hold seed the GA answers exactly that (zero is not a 12-bit code over +-25 deg, so the
  // nearest string, 0.006 deg off, is as close as a binary GA gets); from a random start alone it
  // does not come near.
  const MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  MpcParams seeded = m.mpc, random_only = m.mpc;
  seeded.ga.seed_hold = true;
  random_only.ga.seed_hold = random_only.ga.seed_zero = random_only.ga.warm_start = false;
  MpcInput in;
  in.psi = in.psi_ref = 0.3;
  double worst_seeded = 0, worst_random = 0;
  for (std::uint64_t k = 0; k < 50; ++k) {
    in.seq = k;
    MpcController a(seeded, m.sample_period_s), b(random_only, m.sample_period_s);
    worst_seeded = std::max(worst_seeded, std::abs(a.step(in).delta));
    worst_random = std::max(worst_random, std::abs(b.step(in).delta));
  }
  EXPECT_LT(worst_seeded, deg2rad(0.01));
  EXPECT_GT(worst_random, deg2rad(0.1));
}

TEST(GaBudget, TheShippedGaFitsHalfASamplePeriodAndAHugeOneDoesNot) {
  // check_ga_budget times the configured GA itself (the fastest of five trials, so one preemption
  // cannot reject a budget that fits): the shipped missions pass, a GA a million times larger fails.
  for (const char* name : {"cable_tracking", "waypoints"}) {
    const MissionConfig m = load_mission(kRepo + "/config/missions/" + name + ".yaml");
    EXPECT_NO_THROW(check_ga_budget(m)) << name;
  }
  MissionConfig huge = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  huge.mpc.ga.population = 100000;
  huge.mpc.ga.generations = 10000;
  try {
    check_ga_budget(huge);
    ADD_FAILURE() << "a GA of 1e9 evaluations per tick passed the budget check";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "mpc.ga");
  }
}
