#include "auv/common/mission_config.hpp"

#include <algorithm>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "auv/common/angles.hpp"
#include "auv/common/config_reader.hpp"
#include "auv/common/lateral_model.hpp"
#include "auv/common/params.hpp"

namespace auv {
namespace {

constexpr double kBig = 1e9;

std::string complex_text(const std::complex<double>& z) {
  char buf[96];
  if (std::abs(z.imag()) < 1e-12) std::snprintf(buf, sizeof buf, "%+.6g", z.real());
  else std::snprintf(buf, sizeof buf, "%+.6g%+.6gi", z.real(), z.imag());
  return buf;
}

// The eigenvalue of m with the largest real part.
template <typename Matrix>
std::complex<double> rightmost_eigenvalue(const Matrix& m) {
  const Eigen::EigenSolver<Matrix> es(m, false);
  std::complex<double> worst(-1e300, 0);
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
    if (es.eigenvalues()(i).real() > worst.real()) worst = es.eigenvalues()(i);
  return worst;
}

// Marginal stability is allowed (heading is an integrator: an eigenvalue 0); growth is not.
constexpr double kUnstableAbove = 1e-9;

// A vehicle whose Eq. 17 model is unstable at its speed (a damping coefficient of the wrong sign)
// would fly states growing without bound into NaN: reject it when loading, naming the eigenvalue.
void check_vehicle_model(const ConfigSection& s, const VehicleParams& v) {
  plant::LateralModel lm;
  try {
    lm = plant::build_lateral_model(v, v.speed_mps);
  } catch (const std::invalid_argument& e) {
    s.fail("prime", e.what());
  }
  const std::complex<double> worst = rightmost_eigenvalue(lm.A);
  if (!std::isfinite(worst.real()) || worst.real() > kUnstableAbove) {
    char why[320];
    std::snprintf(why, sizeof why,
                  "the lateral model E^-1 F (paper Eq. 17) at %g m/s is unstable: eigenvalue %s 1/s (a mode growing "
                  "by e every %.3g s); is a damping coefficient of the wrong sign?",
                  v.speed_mps, complex_text(worst).c_str(), 1.0 / worst.real());
    s.fail("prime", why);
  }
}

// The yaw model the MPC predicts with: marginally stable (heading integrates the yaw rate), and the
// rudder must move it (f, or the pair (e, f), gives control authority).
void check_yaw_model(const ConfigSection& s, const YawModelParams& m) {
  Eigen::Matrix2d A;
  A << m.a, m.b, m.c, m.d;
  const Eigen::Vector2d B(m.e, m.f);
  const std::complex<double> worst = rightmost_eigenvalue(A);
  if (worst.real() > kUnstableAbove)
    s.fail("", "the yaw model [a b; c d] (paper Eq. 19) is unstable: eigenvalue " + complex_text(worst) +
                   " 1/s; an MPC predicting with it steers to a divergent forecast");
  if (std::abs(m.f) < 1e-12)
    s.fail("f", "f = 0 gives the rudder no control authority over the yaw rate (the MPC could not steer)");
  Eigen::Matrix2d C;
  C << B, A * B;
  if (Eigen::FullPivLU<Eigen::Matrix2d>(C).rank() < 2)
    s.fail("", "the yaw model is not controllable from the rudder ([B AB] has rank < 2 with B = [e f])");
}

std::string short_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// plant.target when enabled: the keys of its kind, and none of the other kind's (a key that would
// be ignored is an error, not a surprise). Types, ranges and allowed values: common/src/params/.
void read_target(const params::ParamReader& tgt, TargetParams& t) {
  t.kind = tgt.choice("kind") == "cable" ? TargetKind::kCable : TargetKind::kFleeingPoint;
  const std::vector<const char*> fleeing_keys = {"x0_m", "y0_m", "speed_mps", "heading_deg"};
  const std::vector<const char*> cable_keys = {"cable", "lookahead_m", "echo_noise_m", "miss_probability", "seed"};
  if (t.kind == TargetKind::kFleeingPoint) {
    for (const char* key : cable_keys)
      if (tgt.has(key)) tgt.fail(key, "applies to kind: cable only");
    t.x0_m = tgt.number("x0_m");
    t.y0_m = tgt.number("y0_m");
    t.speed_mps = tgt.number("speed_mps");
    t.heading_rad = tgt.radians("heading_deg");
    t.sonar_range_m = tgt.number("sonar_range_m");
    return;
  }
  for (const char* key : fleeing_keys)
    if (tgt.has(key))
      tgt.fail(key, "applies to kind: fleeing_point only (a cable lies still on the seabed: its polyline is in cable)");
  const std::vector<params::ParamReader> points = tgt.sections("cable");
  double length_m = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    t.cable.push_back({points[i].number("x_m"), points[i].number("y_m")});
    if (i == 0) continue;
    const double segment_m = std::hypot(t.cable[i].x_m - t.cable[i - 1].x_m, t.cable[i].y_m - t.cable[i - 1].y_m);
    // A segment without length has no direction: the cable's direction there is undefined.
    if (segment_m < 1e-3)
      points[i].fail("", "the same point as cable[" + std::to_string(i - 1) + "] (a zero-length segment)");
    length_m += segment_m;
  }
  t.sonar_range_m = tgt.number("sonar_range_m");
  t.lookahead_m = tgt.number("lookahead_m");
  if (t.lookahead_m >= t.sonar_range_m)
    tgt.fail("lookahead_m", "must be shorter than sonar_range_m (" + short_text(t.sonar_range_m) +
                                " m): the echo would never be within the sonar's range");
  if (t.lookahead_m >= length_m)
    tgt.fail("lookahead_m", "must be shorter than the cable (" + short_text(length_m) + " m): there would be no echo");
  t.echo_noise_m = tgt.number("echo_noise_m");
  t.miss_probability = tgt.number("miss_probability");  // [0, 1): at 1 the sonar never returns an echo
  t.seed = static_cast<std::uint64_t>(tgt.integer("seed"));
}

// The pursuit laws' keys for the target's kind, and the sonar watch of both kinds.
void read_cable_guidance(const params::ParamReader& g, MissionConfig& m) {
  GuidanceParams& p = m.guidance;
  p.target_kind = m.plant.target.kind;
  if (p.target_kind == TargetKind::kCable) {
    p.cable_direction_baseline_m = g.number("cable_direction_baseline_m");
    p.cable_direction_filter_gain = g.number("cable_direction_filter_gain");
    // pursuit: the paper's, of the biased echo; ilos: integral action across the offset line.
    const std::string steering = g.choice("steering");
    if (steering == "los") g.fail("steering", "'los' is not one of: pursuit, ilos (los follows waypoint legs)");
    p.steering = steering == "ilos" ? Steering::kIlos : Steering::kPursuit;
    if (p.steering == Steering::kIlos && p.law == GuidanceLaw::kPng)
      g.fail("steering", "ilos steers along the offset line; png turns with the line of sight: choose one");
    if (p.steering == Steering::kIlos) p.ilos_kappa = g.number("ilos_kappa");
  } else {
    for (const char* key : {"cable_direction_baseline_m", "cable_direction_filter_gain", "steering", "ilos_kappa"})
      if (g.has(key)) g.fail(key, "applies to plant.target.kind: cable only");
  }
  p.echo_lost_warn_s = g.number("echo_lost_warn_s");
  p.echo_lost_abort_s = g.number("echo_lost_abort_s");
  if (p.echo_lost_abort_s <= p.echo_lost_warn_s)
    g.fail("echo_lost_abort_s",
           "must be longer than echo_lost_warn_s (" + short_text(p.echo_lost_warn_s) + " s): the warning comes first");
}

VehicleParams read_vehicle(const ConfigFile& f) {
  const ConfigSection s = f.root();
  VehicleParams v;
  v.name = s.text("name");
  v.source = s.text("source");
  v.length_m = s.number("length_m", 0.1, 500);
  v.rho_kgpm3 = s.number("rho_kgpm3", 900, 1100);
  v.g_mps2 = s.number("g_mps2", 9.7, 9.9);
  v.weight_n = s.number("weight_n", 1, kBig);
  v.zg_m = s.number("zg_m", -10, 10);
  v.ix_kgm2 = s.number("ix_kgm2", 1e-6, kBig);
  v.iz_kgm2 = s.number("iz_kgm2", 1e-6, kBig);
  v.ixz_kgm2 = s.number("ixz_kgm2", -kBig, kBig);
  v.speed_mps = s.number("speed_mps", 0.1, 20);
  const ConfigSection p = s.section("prime");
  auto c = [&](const char* key) { return p.number(key, -10, 10); };
  auto& d = v.prime;
  d.yvdot = c("yvdot");
  d.yrdot = c("yrdot");
  d.ypdot = c("ypdot");
  d.nvdot = c("nvdot");
  d.nrdot = c("nrdot");
  d.npdot = c("npdot");
  d.kvdot = c("kvdot");
  d.krdot = c("krdot");
  d.kpdot = c("kpdot");
  d.yv = c("yv");
  d.yr = c("yr");
  d.yp = c("yp");
  d.nv = c("nv");
  d.nr = c("nr");
  d.np = c("np");
  d.kv = c("kv");
  d.kr = c("kr");
  d.kp = c("kp");
  d.ydr = c("ydr");
  d.ndr = c("ndr");
  d.kdr = c("kdr");
  const ConfigSection st = s.section("steering");
  v.steering_surfaces = static_cast<int>(st.integer("surfaces", 1, 8));
  v.rudder_limit_rad = st.angle_deg("limit_deg", 1, 60);
  v.rudder_rate_limit_radps = st.angle_deg("rate_limit_deg_per_s", 0.1, 1000);
  check_vehicle_model(s, v);
  if (s.has("nonlinear")) {
    const ConfigSection nl = s.section("nonlinear");
    auto prime = [&](const char* key) { return nl.number(key, -10, 10); };
    VehicleParams::Nonlinear n{};
    n.xudot = prime("xudot");
    n.xvv = prime("xvv");
    n.xrr = prime("xrr");
    n.xvr = prime("xvr");
    n.xvp = prime("xvp");
    n.xpp = prime("xpp");
    n.xpr = prime("xpr");
    n.xrdr = prime("xrdr");
    n.xvdr = prime("xvdr");
    n.xdrdr = prime("xdrdr");
    n.kpn = prime("kpn");
    n.ixy_kgm2 = nl.number("ixy_kgm2", -kBig, kBig);
    n.iyz_kgm2 = nl.number("iyz_kgm2", -kBig, kBig);
    n.cdy = nl.number("cdy", 0, 10);
    n.hx_m = nl.number("hx_m", 0, v.length_m);
    n.cd0 = nl.number("cd0", 1e-6, 1);
    n.advance_m_per_rad = nl.number("advance_m_per_rad", 1e-6, 1);
    n.thrust_ct = nl.number("thrust_ct", 1e-6, 1);
    v.nonlinear = n;
  }
  return v;
}

YawModelParams read_yaw_model(const ConfigFile& f) {
  const ConfigSection s = f.root();
  YawModelParams m;
  m.produced_by = s.text("produced_by");
  m.speed_mps = s.number("speed_mps", 0.1, 20);
  m.a = s.number("a", -100, 100);
  m.b = s.number("b", -100, 100);
  m.c = s.number("c", -100, 100);
  m.d = s.number("d", -100, 100);
  m.e = s.number("e", -100, 100);
  m.f = s.number("f", -100, 100);
  check_yaw_model(s, m);
  return m;
}

// The goal's hold window and what counts as a calm vehicle in it (offset_tolerance_m: cable only,
// read with the guidance law). Absent keys, and absent maps, take their declared defaults.
void read_goal(const params::ParamReader& goal, MissionConfig& m) {
  GoalParams& g = m.goal;
  // The window judged must fit in the mission: a longer one could never be held, and the flight
  // would be flown for nothing (a short test flight says its own, shorter window).
  g.hold_s = goal.number("hold_s");
  const double mission_s = static_cast<double>(m.ticks) * m.sample_period_s;
  if (g.hold_s > mission_s)
    goal.fail("hold_s", "the window judged (" + short_text(g.hold_s) + " s) is longer than the mission (" +
                            std::to_string(m.ticks) + " ticks of " + short_text(m.sample_period_s) +
                            " s = " + short_text(mission_s) + " s): the goal could never be reached");
  const params::ParamReader calm = goal.section_or_empty("calm");
  g.rudder_swing_max_rad = calm.radians("rudder_swing_max_deg");
  g.heading_swing_max_rad = calm.radians("heading_swing_max_deg");
  const params::ParamReader lc = goal.section_or_empty("limit_cycle");
  g.limit_cycle_rudder_swing_rad = lc.radians("rudder_swing_deg");
  g.limit_cycle_heading_swing_rad = lc.radians("heading_swing_deg");
  g.limit_cycle_periods = static_cast<int>(lc.integer("periods"));
  g.limit_cycle_max_period_s = lc.number("max_period_s");
}

template <typename T, typename Reader>
T load_strict(const std::string& path, Reader read) {
  ConfigFile f(path);
  T out = read(f);
  f.check_no_unknown_keys();
  return out;
}

}  // namespace

VehicleParams load_vehicle(const std::string& path) { return load_strict<VehicleParams>(path, read_vehicle); }

YawModelParams load_yaw_model(const std::string& path) { return load_strict<YawModelParams>(path, read_yaw_model); }

MissionConfig load_mission(const std::string& path) {
  ConfigFile f(path);
  // Each key's type, range, allowed values and default come from its declaration (common/src/params/);
  // what is left here is which keys apply together, and the checks across keys.
  const params::ParamReader root(f.root(), params::mission_params());
  MissionConfig m;
  m.file = path;

  const params::ParamReader mis = root.section("mission");
  m.name = mis.text("name");
  m.sample_period_s = mis.number("sample_period_s");
  m.ticks = static_cast<std::uint64_t>(mis.integer("ticks"));
  m.clock = mis.choice("clock") == "realtime" ? ClockMode::kRealtime : ClockMode::kLockstep;
  m.vehicle_id = static_cast<std::uint32_t>(mis.integer("vehicle_id"));
  m.stall_timeout_s = mis.number("stall_timeout_s");
  if (m.stall_timeout_s <= 2 * m.sample_period_s)
    mis.fail("stall_timeout_s",
             "must be longer than two sample periods (" + std::to_string(2 * m.sample_period_s) + " s)");

  const std::string vehicle_file = root.path("vehicle");
  m.vehicle = load_vehicle(vehicle_file);

  const params::ParamReader plant = root.section("plant");
  const params::ParamReader init = plant.section("initial");
  m.plant.x0_m = init.number("x_m");
  m.plant.y0_m = init.number("y_m");
  m.plant.psi0_rad = wrap_pi(init.radians("psi_deg"));
  m.plant.inner_steps = static_cast<int>(plant.integer("inner_steps"));
  m.plant.model = plant.choice("model") == "nonlinear" ? PlantModel::kNonlinear : PlantModel::kLinear;
  if (m.plant.model == PlantModel::kNonlinear && !m.vehicle.nonlinear)
    throw ConfigError(vehicle_file, "nonlinear",
                      "missing: mission " + path +
                          " asks for plant.model: nonlinear, which needs the vehicle's "
                          "nonlinear coefficients (see config/vehicles/nps_auv.yaml)");
  const params::ParamReader cur = plant.section("current");
  m.plant.current.speed_mps = cur.number("speed_mps");
  m.plant.current.direction_rad = cur.radians("direction_deg");
  const params::ParamReader tgt = plant.section("target");
  m.plant.target.enabled = tgt.boolean("enabled");
  if (m.plant.target.enabled) read_target(tgt, m.plant.target);
  const params::ParamReader noise = plant.section("noise");
  m.plant.noise.enabled = noise.boolean("enabled");
  m.plant.noise.seed = static_cast<std::uint64_t>(noise.integer("seed"));
  m.plant.noise.position_m = noise.number("position_m");
  m.plant.noise.heading_rad = noise.radians("heading_deg");
  m.plant.noise.yaw_rate_radps = noise.radians("yaw_rate_deg_per_s");
  m.plant.noise.position_correlation_s = noise.number("position_correlation_s");
  m.plant.noise.sample_period_s = m.sample_period_s;

  const params::ParamReader g = root.section("guidance");
  const std::string law = g.choice("law");
  if (law != "waypoints") {
    m.guidance.law = law == "png" ? GuidanceLaw::kPng : GuidanceLaw::kPurePursuit;
    if (!m.plant.target.enabled) g.fail("law", law + " needs a target: set plant.target.enabled to true");
    m.guidance.navigation_constant = g.number("navigation_constant");
    m.guidance.bias_m = g.number("bias_m");
    m.guidance.bias_after_samples = static_cast<int>(g.integer("bias_after_samples"));
    if (m.guidance.bias_m != 0 && static_cast<std::uint64_t>(m.guidance.bias_after_samples) >= m.ticks)
      g.fail("bias_after_samples", "the bias would start at tick " + std::to_string(m.guidance.bias_after_samples) +
                                       ", after the mission's last (" + std::to_string(m.ticks - 1) +
                                       "): it would never be flown");
    read_cable_guidance(g, m);
    m.goal.offset_tolerance_m = root.section_or_empty("goal").number("offset_tolerance_m");
  } else {
    m.guidance.law = GuidanceLaw::kWaypoints;
    for (const params::ParamReader& w : g.sections("waypoints"))
      m.guidance.waypoints.push_back({w.number("x_m"), w.number("y_m")});
    m.guidance.acceptance_radius_m = g.number("acceptance_radius_vehicle_lengths") * m.vehicle.length_m;
    const std::string steering = g.choice("steering");
    m.guidance.steering = steering == "los"    ? Steering::kLos
                          : steering == "ilos" ? Steering::kIlos
                                               : Steering::kPursuit;
    if (m.guidance.steering != Steering::kPursuit) m.guidance.lookahead_m = g.number("lookahead_m");
    if (m.guidance.steering == Steering::kIlos) m.guidance.ilos_kappa = g.number("ilos_kappa");
    if (g.has("current")) {
      const params::ParamReader c = g.section("current");
      auto& w = m.guidance.current;
      w.enabled = true;
      w.filter_s = c.number("filter_s");
      w.compensate = c.boolean("compensate");
      w.min_speed_made_good_mps = c.number("min_speed_made_good_mps");
      w.unreachable_abort_s = c.number("unreachable_abort_s");
    }
  }
  m.guidance.speed_through_water_mps = m.vehicle.speed_mps;

  read_goal(root.section_or_empty("goal"), m);

  const params::ParamReader mpc = root.section("mpc");
  const std::string model_file = mpc.path("model");
  m.mpc.model = load_yaw_model(model_file);
  if (std::abs(m.mpc.model.speed_mps - m.vehicle.speed_mps) > 1e-6)
    mpc.fail("model", "the yaw model in " + model_file + " is for " + std::to_string(m.mpc.model.speed_mps) +
                          " m/s but the vehicle runs at " + std::to_string(m.vehicle.speed_mps) + " m/s");
  if (mpc.has("model_schedule")) {
    m.mpc.schedule.push_back(m.mpc.model);
    for (const params::ParamReader& e : mpc.sections("model_schedule")) {
      const std::string file = e.path("model");
      YawModelParams y = load_yaw_model(file);
      for (const YawModelParams& other : m.mpc.schedule)
        if (std::abs(other.speed_mps - y.speed_mps) < 1e-6)
          e.fail("model", "the yaw model in " + file + " is for " + short_text(y.speed_mps) +
                              " m/s, a speed the schedule (with mpc.model) already has");
      m.mpc.schedule.push_back(std::move(y));
    }
    std::sort(m.mpc.schedule.begin(), m.mpc.schedule.end(),
              [](const YawModelParams& a, const YawModelParams& b) { return a.speed_mps < b.speed_mps; });
  }
  m.mpc.solver = mpc.choice("solver") == "qp" ? SolverKind::kQp : SolverKind::kGa;
  m.mpc.prediction_horizon = static_cast<int>(mpc.integer("prediction_horizon"));
  m.mpc.control_horizon = static_cast<int>(mpc.integer("control_horizon"));
  if (m.mpc.control_horizon > m.mpc.prediction_horizon)
    mpc.fail("control_horizon", "must not exceed prediction_horizon");
  m.mpc.q = mpc.number("q");
  m.mpc.r = mpc.number("r");
  m.mpc.rudder_limit_rad = mpc.radians("rudder_limit_deg");
  if (m.mpc.rudder_limit_rad > m.vehicle.rudder_limit_rad + 1e-12)
    mpc.fail("rudder_limit_deg",
             "exceeds the vehicle's steering limit of " + std::to_string(rad2deg(m.vehicle.rudder_limit_rad)) + " deg");
  if (mpc.has("rudder_rate_limit_deg_per_s")) {  // absent: no slew constraint
    m.mpc.rudder_rate_limit_radps = mpc.radians("rudder_rate_limit_deg_per_s");
    if (m.mpc.rudder_rate_limit_radps > m.vehicle.rudder_rate_limit_radps + 1e-12)
      mpc.fail("rudder_rate_limit_deg_per_s", "exceeds the vehicle's steering slew rate of " +
                                                  std::to_string(rad2deg(m.vehicle.rudder_rate_limit_radps)) +
                                                  " deg/s");
  }
  const params::ParamReader ga = mpc.section("ga");
  m.mpc.ga.population = static_cast<int>(ga.integer("population"));
  m.mpc.ga.generations = static_cast<int>(ga.integer("generations"));
  m.mpc.ga.mutation_probability = ga.number("mutation_probability");
  m.mpc.ga.crossover_probability = ga.number("crossover_probability");
  m.mpc.ga.elites = static_cast<int>(ga.integer("elites"));
  if (m.mpc.ga.elites >= m.mpc.ga.population) ga.fail("elites", "must be smaller than population");
  m.mpc.ga.seed = static_cast<std::uint64_t>(ga.integer("seed"));
  if (ga.has("warm_start"))
    ga.fail("warm_start", "replaced by first_generation: {previous_plan: true} (and hold, zero: the other seeds)");
  m.mpc.ga.encoding = ga.choice("encoding") == "real" ? GaEncoding::kReal : GaEncoding::kBinary;
  if (m.mpc.ga.encoding == GaEncoding::kBinary) {
    m.mpc.ga.bits_per_gene = static_cast<int>(ga.integer("bits_per_gene"));
    m.mpc.ga.gray_code = ga.boolean("gray_code");
  } else {
    for (const char* key : {"bits_per_gene", "gray_code"})
      if (ga.has(key)) ga.fail(key, "applies to encoding: binary only");
  }
  const std::string selection = ga.choice("selection");
  m.mpc.ga.selection = selection == "sus"          ? GaSelection::kSus
                       : selection == "tournament" ? GaSelection::kTournament
                                                   : GaSelection::kRoulette;
  if (m.mpc.ga.selection != GaSelection::kTournament)
    m.mpc.ga.fitness = ga.choice("fitness") == "window" ? GaFitness::kWindow : GaFitness::kInverse;
  else if (ga.has("fitness"))
    ga.fail("fitness", "applies to selection: roulette or sus only (a tournament compares costs)");
  // Absent: a random first generation only, as the paper's GA without a-priori knowledge.
  const params::ParamReader first = ga.section_or_empty("first_generation");
  m.mpc.ga.seed_hold = first.boolean("hold");
  m.mpc.ga.seed_zero = first.boolean("zero");
  m.mpc.ga.warm_start = first.boolean("previous_plan");
  const int seeds = int{m.mpc.ga.seed_hold} + int{m.mpc.ga.seed_zero} + int{m.mpc.ga.warm_start};
  if (seeds >= m.mpc.ga.population) ga.fail("first_generation", "more seeded individuals than the population holds");
  m.mpc.reference_preview = mpc.boolean("reference_preview");
  if (m.mpc.reference_preview &&
      (m.guidance.law != GuidanceLaw::kWaypoints || m.guidance.steering == Steering::kPursuit))
    mpc.fail("reference_preview", "guidance previews the reference of waypoint legs flown by los or ilos only");
  if (m.mpc.reference_preview && m.mpc.prediction_horizon > 32)
    mpc.fail("reference_preview",
             "previews at most 32 ticks (HeadingReference.psi_ref_preview): prediction_horizon is " +
                 std::to_string(m.mpc.prediction_horizon));
  if (m.mpc.reference_preview) m.guidance.preview_ticks = m.mpc.prediction_horizon;
  const params::ParamReader offset_free = mpc.section_or_empty("offset_free");
  m.mpc.offset_free.enabled = offset_free.boolean("enabled");
  m.mpc.offset_free.filter_gain = offset_free.number("filter_gain");

  f.check_no_unknown_keys();
  return m;
}

YawModelParams scheduled_model(const std::vector<YawModelParams>& schedule, double speed_mps) {
  if (speed_mps <= schedule.front().speed_mps) return schedule.front();
  if (speed_mps >= schedule.back().speed_mps) return schedule.back();
  std::size_t i = 1;
  while (schedule[i].speed_mps < speed_mps) ++i;
  const YawModelParams &lo = schedule[i - 1], &hi = schedule[i];
  const double t = (speed_mps - lo.speed_mps) / (hi.speed_mps - lo.speed_mps);
  const auto mix = [t](double a, double b) { return a + t * (b - a); };
  YawModelParams y;
  y.a = mix(lo.a, hi.a), y.b = mix(lo.b, hi.b), y.c = mix(lo.c, hi.c);
  y.d = mix(lo.d, hi.d), y.e = mix(lo.e, hi.e), y.f = mix(lo.f, hi.f);
  y.speed_mps = speed_mps;
  y.produced_by = "interpolated in the speed schedule";
  return y;
}

const char* to_string(ClockMode c) { return c == ClockMode::kRealtime ? "realtime" : "lockstep"; }
const char* to_string(GuidanceLaw g) {
  switch (g) {
    case GuidanceLaw::kWaypoints:
      return "waypoints";
    case GuidanceLaw::kPng:
      return "png";
    default:
      return "pure_pursuit";
  }
}
const char* to_string(Steering s) {
  switch (s) {
    case Steering::kLos:
      return "los";
    case Steering::kIlos:
      return "ilos";
    default:
      return "pursuit";
  }
}
const char* to_string(SolverKind s) { return s == SolverKind::kQp ? "qp" : "ga"; }
const char* to_string(TargetKind k) { return k == TargetKind::kCable ? "cable" : "fleeing_point"; }
const char* to_string(PlantModel p) { return p == PlantModel::kNonlinear ? "nonlinear" : "linear"; }

}  // namespace auv
