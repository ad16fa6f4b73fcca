// Google Benchmark of the algorithm cores (no DDS): one MPC step with the GA at the paper's Table 1
// settings (the shipped GA of the mission file, without and with the previous plan among its seeds,
// and the real-coded tournament GA it replaced, as a baseline of the same run), one MPC step with
// the exact QP, one plant step, one guidance step; and, beside each, the floor it is judged against:
// the GA's cost evaluations alone, the unconstrained solve of the same quadratic, the cost of
// reading the clock.
//
// The inputs are not made up: the fixture flies the default mission (cable_tracking, 1000 ticks)
// once with the same cores, as auv_sim does, and every benchmark replays that mission's ticks in
// order, so saturated turns and the steady state weigh as they do in flight.
//
// Besides Google Benchmark's mean, each benchmark reports per-step percentiles as counters
// (p50_us, p99_us, max_us): every step is timed on CLOCK_MONOTONIC (one clock read per step,
// BM_ClockRead says what that costs).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "auv/common/mission_config.hpp"
#include "auv/common/random.hpp"
#include "ga_optimizer.hpp"
#include "guidance_core.hpp"
#include "guidance_logic.hpp"
#include "mpc_controller.hpp"
#include "mpc_logic.hpp"
#include "mpc_problem.hpp"
#include "plant_core.hpp"
#include "plant_logic.hpp"
#include "qp_solver.hpp"
#include "yaw_model.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// One flown mission: what each core saw at every tick.
struct Flight {
  auv::MissionConfig mission;
  std::vector<auv::mpc::MpcInput> mpc_inputs;
  std::vector<auv::guidance::GuidanceInput> guidance_inputs;
  std::vector<double> rudder;  // the command applied at each tick [rad]
};

const Flight& flight() {
  static const Flight f = [] {
    Flight fl;
    fl.mission = auv::load_mission(AUV_SOURCE_DIR "/config/missions/cable_tracking.yaml");
    const auv::MissionConfig& m = fl.mission;
    auv::plant::PlantLogic plant(m, 1.5 * m.sample_period_s);
    auv::guidance::GuidanceLogic guidance(m);
    auv::mpc::MpcLogic mpc(m);
    while (plant.seq() < m.ticks) {
      const auv::msg::VehicleState s = plant.state();
      auv::msg::TargetContact c = plant.contact();
      const auv::msg::HeadingReference ref = guidance.step(s, guidance.needs_contact() ? &c : nullptr);
      const auv::msg::RudderCommand cmd = mpc.step(s, ref);
      auv::mpc::MpcInput in;
      in.seq = s.seq();
      in.x = s.x();
      in.y = s.y();
      in.psi = s.psi();
      in.r = s.r();
      in.psi_ref = ref.psi_ref();
      in.u_prev = s.rudder();
      fl.mpc_inputs.push_back(in);
      auv::guidance::GuidanceInput g;
      g.seq = s.seq();
      g.x = s.x();
      g.y = s.y();
      g.psi = s.psi();
      g.target_valid = c.valid();
      g.target_x = c.x();
      g.target_y = c.y();
      fl.guidance_inputs.push_back(g);
      fl.rudder.push_back(cmd.delta());
      const bool done = ref.mission_complete();
      plant.advance(&cmd);
      if (done) break;
    }
    return fl;
  }();
  return f;
}

auv::mpc::MpcProblem problem_of(const auv::mpc::DiscreteYawModel& model, const auv::MpcParams& p,
                                const auv::mpc::MpcInput& in) {
  return auv::mpc::make_problem(model, p.prediction_horizon, p.control_horizon, p.q, p.r, p.rudder_limit_rad, in.psi,
                                in.r, in.psi_ref, in.u_prev);
}

// Times every step of a benchmark loop: lap() after each step. Reports p50/p99/max in us.
class StepTimes {
 public:
  explicit StepTimes(const benchmark::State& state) {
    laps_.reserve(static_cast<std::size_t>(std::min<benchmark::IterationCount>(state.max_iterations, 4000000)));
    last_ = Clock::now();
  }
  void lap() {
    const auto t = Clock::now();
    laps_.push_back(std::chrono::duration<double, std::micro>(t - last_).count());
    last_ = t;
  }
  // The next step is not to be counted (e.g. a reset between two passes over the mission).
  void skip() { last_ = Clock::now(); }
  void report(benchmark::State& state) {
    if (laps_.empty()) return;
    std::sort(laps_.begin(), laps_.end());
    auto at = [&](double q) {
      return laps_[std::min(laps_.size() - 1, static_cast<std::size_t>(q * static_cast<double>(laps_.size())))];
    };
    state.counters["p50_us"] = at(0.50);
    state.counters["p99_us"] = at(0.99);
    state.counters["max_us"] = laps_.back();
    state.counters["steps"] = static_cast<double>(laps_.size());
  }

 private:
  std::vector<double> laps_;
  Clock::time_point last_;
};

// One MPC step as auv_mpc runs it (MpcController::step: the problem, the exact QP as the GA's
// yardstick, then the solver of the mission), replaying the mission's ticks in order.
void run_mpc_steps(benchmark::State& state, const auv::MpcParams& params) {
  const Flight& f = flight();
  auv::mpc::MpcController mpc(params, f.mission.sample_period_s);
  StepTimes times(state);
  std::size_t k = 0;
  for (auto _ : state) {
    auv::mpc::MpcOutput out = mpc.step(f.mpc_inputs[k]);
    benchmark::DoNotOptimize(out);
    if (++k == f.mpc_inputs.size()) k = 0;
    times.lap();
  }
  times.report(state);
  state.counters["population"] = params.ga.population;
  state.counters["generations"] = params.ga.generations;
}

// The shipped GA (mission file), as auv_mpc runs it by default: no history among its seeds.
void BM_MpcStepGa(benchmark::State& state) {
  auv::MpcParams p = flight().mission.mpc;
  p.solver = auv::SolverKind::kGa;
  p.ga.warm_start = false;
  run_mpc_steps(state, p);
}
BENCHMARK(BM_MpcStepGa);

// The GA before issue 12 (real-coded, binary tournament, random first generation), same ticks.
void BM_MpcStepGaRealTournament(benchmark::State& state) {
  auv::MpcParams p = flight().mission.mpc;
  p.solver = auv::SolverKind::kGa;
  p.ga.encoding = auv::GaEncoding::kReal;
  p.ga.selection = auv::GaSelection::kTournament;
  p.ga.seed_hold = p.ga.seed_zero = p.ga.warm_start = false;
  run_mpc_steps(state, p);
}
BENCHMARK(BM_MpcStepGaRealTournament);

void BM_MpcStepGaWarm(benchmark::State& state) {
  auv::MpcParams p = flight().mission.mpc;
  p.solver = auv::SolverKind::kGa;
  p.ga.warm_start = true;
  run_mpc_steps(state, p);
}
BENCHMARK(BM_MpcStepGaWarm);

void BM_MpcStepQp(benchmark::State& state) {
  auv::MpcParams p = flight().mission.mpc;
  p.solver = auv::SolverKind::kQp;
  run_mpc_steps(state, p);
}
BENCHMARK(BM_MpcStepQp);

// The shipped GA alone (no problem building, no QP yardstick, no seeds: a random first generation).
void BM_GaSolve(benchmark::State& state) {
  const Flight& f = flight();
  const auv::MpcParams& p = f.mission.mpc;
  const auv::mpc::DiscreteYawModel model = auv::mpc::discretise_zoh(p.model, f.mission.sample_period_s);
  std::vector<auv::mpc::MpcProblem> problems;
  for (const auto& in : f.mpc_inputs) problems.push_back(problem_of(model, p, in));
  const auv::mpc::GaOptimizer ga(p.ga);
  StepTimes times(state);
  std::size_t k = 0;
  int evaluations = 0;
  for (auto _ : state) {
    auv::mpc::GaResult r = ga.solve(problems[k], auv::Random::mix(p.ga.seed, k));
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r);
    if (++k == problems.size()) k = 0;
    times.lap();
  }
  times.report(state);
  state.counters["evaluations"] = evaluations;
}
BENCHMARK(BM_GaSolve);

// The floor of a GA step: its cost evaluations alone (population x (generations + 1) calls of
// cost() on the same problems, on genes drawn beforehand), without selection, crossover, mutation.
void BM_GaCostEvaluations(benchmark::State& state) {
  const Flight& f = flight();
  const auv::MpcParams& p = f.mission.mpc;
  const auv::mpc::DiscreteYawModel model = auv::mpc::discretise_zoh(p.model, f.mission.sample_period_s);
  std::vector<auv::mpc::MpcProblem> problems;
  for (const auto& in : f.mpc_inputs) problems.push_back(problem_of(model, p, in));
  const int n = p.ga.population * (p.ga.generations + 1), g = p.control_horizon;
  std::vector<double> genes(static_cast<std::size_t>(n) * g);
  auv::Random rng(7);
  for (double& v : genes) v = rng.uniform(-p.rudder_limit_rad, p.rudder_limit_rad);
  StepTimes times(state);
  std::size_t k = 0;
  for (auto _ : state) {
    double best = 1e300;
    for (int i = 0; i < n; ++i)
      best = std::min(best, auv::mpc::cost(problems[k], &genes[static_cast<std::size_t>(i) * g]));
    benchmark::DoNotOptimize(best);
    if (++k == problems.size()) k = 0;
    times.lap();
  }
  times.report(state);
  state.counters["evaluations"] = n;
}
BENCHMARK(BM_GaCostEvaluations);

// The floor of an exact step: building the same quadratic and solving it once, unconstrained
// (one Cholesky solve), which any exact solver must at least do.
void BM_QpUnconstrained(benchmark::State& state) {
  const Flight& f = flight();
  const auv::MpcParams& p = f.mission.mpc;
  const auv::mpc::DiscreteYawModel model = auv::mpc::discretise_zoh(p.model, f.mission.sample_period_s);
  StepTimes times(state);
  std::size_t k = 0;
  for (auto _ : state) {
    const auv::mpc::MpcProblem prob = problem_of(model, p, f.mpc_inputs[k]);
    const auv::mpc::QuadraticForm q = auv::mpc::quadratic_form(prob);
    Eigen::VectorXd u = q.H.llt().solve(-q.g);
    benchmark::DoNotOptimize(u.data());
    if (++k == f.mpc_inputs.size()) k = 0;
    times.lap();
  }
  times.report(state);
}
BENCHMARK(BM_QpUnconstrained);

// One plant step: one sample period (T) of Eq. 17 + kinematics, RK4 inner steps, the actuator.
void BM_PlantStep(benchmark::State& state) {
  const Flight& f = flight();
  const auv::plant::VehicleSimulator start(f.mission.vehicle, f.mission.plant);
  auv::plant::VehicleSimulator sim = start;
  StepTimes times(state);
  std::size_t k = 0;
  for (auto _ : state) {
    auv::plant::StepReport r = sim.step(f.rudder[k], f.mission.sample_period_s);
    benchmark::DoNotOptimize(r);
    if (++k == f.rudder.size()) {  // the mission is over: fly it again, from the start
      k = 0;
      sim = start;
      times.skip();
    } else {
      times.lap();
    }
  }
  times.report(state);
  state.counters["inner_steps"] = f.mission.plant.inner_steps;
}
BENCHMARK(BM_PlantStep);

// One guidance step (pure pursuit with the bias, the default mission's law).
void BM_GuidanceStep(benchmark::State& state) {
  const Flight& f = flight();
  const auv::MissionConfig& m = f.mission;
  auto guidance = std::make_unique<auv::guidance::Guidance>(m.guidance, m.ticks, m.sample_period_s);
  StepTimes times(state);
  std::size_t k = 0;
  for (auto _ : state) {
    auv::guidance::GuidanceOutput out = guidance->step(f.guidance_inputs[k]);
    benchmark::DoNotOptimize(out);
    if (++k == f.guidance_inputs.size()) {  // ticks must come in order: start a new mission
      k = 0;
      guidance = std::make_unique<auv::guidance::Guidance>(m.guidance, m.ticks, m.sample_period_s);
      times.skip();
    } else {
      times.lap();
    }
  }
  times.report(state);
}
BENCHMARK(BM_GuidanceStep);

// What timing one step costs: one read of CLOCK_MONOTONIC (the lap of every benchmark above).
void BM_ClockRead(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(Clock::now());
}
BENCHMARK(BM_ClockRead);

// How good the answers are (not a speed): the GA's cost over the exact optimum, p50 and p99 over the
// mission's ticks, for the shipped GA ("cold": no history) and with the previous plan added to its
// seeds ("warm", the chain along the same ticks). Reported as counters.
void BM_GaQuality(benchmark::State& state) {
  const Flight& f = flight();
  std::vector<double> ratio[2];
  for (int warm = 0; warm < 2; ++warm) {
    auv::MpcParams p = f.mission.mpc;
    p.solver = auv::SolverKind::kGa;
    p.ga.warm_start = warm == 1;
    auv::mpc::MpcController mpc(p, f.mission.sample_period_s);
    for (const auto& in : f.mpc_inputs) {
      const auv::mpc::MpcOutput out = mpc.step(in);
      if (out.optimal_cost > 1e-12) ratio[warm].push_back(out.cost / out.optimal_cost);
    }
    std::sort(ratio[warm].begin(), ratio[warm].end());
  }
  for (auto _ : state) benchmark::DoNotOptimize(ratio[0].data());
  auto p = [](const std::vector<double>& v, double q) {
    return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
  };
  state.counters["cold_cost_ratio_p50"] = p(ratio[0], 0.5);
  state.counters["cold_cost_ratio_p99"] = p(ratio[0], 0.99);
  state.counters["warm_cost_ratio_p50"] = p(ratio[1], 0.5);
  state.counters["warm_cost_ratio_p99"] = p(ratio[1], 0.99);
}
BENCHMARK(BM_GaQuality)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
