// Declarations of the mission file's section mpc: the controller, its yaw models and its GA (read
// by load_mission into MpcParams, GaParams, OffsetFreeParams).
#include "auv/common/params.hpp"

namespace auv::params {
namespace {
const std::vector<std::string> kBinary = {"binary"};
}  // namespace

std::vector<ParamDecl> mpc_section_params() {
  return {
      map("mpc").titled("mpc: the controller").means("the MPC: its yaw model, horizons, weights, limits and solver"),
      path("mpc.model")
          .eg("../models/nps_auv_u1_5_nonlinear.yaml")
          .means("the yaw model of paper Eq. 19 (config/models/) at the vehicle's speed_mps, relative to this file"),
      list("mpc.model_schedule")
          .optional_none("mpc.model at every speed (the paper)")
          .at_least_items(1, "needs at least 1 entry (a speed other than mpc.model's)")
          .eg_items(
              {"{model: ../models/nps_auv_u1_0_nonlinear.yaml}", "{model: ../models/nps_auv_u1_25_nonlinear.yaml}",
               "{model: ../models/nps_auv_u1_75_nonlinear.yaml}", "{model: ../models/nps_auv_u2_0_nonlinear.yaml}"})
          .means("yaw models at other speeds: the MPC interpolates between them at the measured speed"),
      path("mpc.model_schedule[].model").means("a yaw model at a speed the schedule does not have yet"),
      choice("mpc.solver", {"ga", "qp"}).eg("ga").means("ga: the paper's genetic algorithm; qp: the exact optimum"),
      integer("mpc.prediction_horizon").irange(1, 100).eg("15").means("Hp (paper Table 1: 5)"),
      integer("mpc.control_horizon").irange(1, 100).eg("3").means("Hc, at most Hp; the rudder is held after it"),
      number("mpc.q").range(0, 1e6).in("1/rad^2").eg("1.0").means("weight on the heading error"),
      number("mpc.r").range(0, 1e6).in("1/rad^2").eg("0.5").means("weight on the rudder moves"),
      number("mpc.rudder_limit_deg")
          .range(0.1, 60)
          .in("deg")
          .eg("25.0")
          .means("|u| at most this, within the vehicle's steering limit"),
      number("mpc.rudder_rate_limit_deg_per_s")
          .range(0.1, 1000)
          .in("deg/s")
          .optional_none("no slew constraint (Table 1)")
          .eg("20.0")
          .means("the rudder's slew as a constraint of the optimisation, at most the vehicle's"),
      boolean("mpc.reference_preview")
          .optional("false")
          .means("fly the reference guidance previews over the horizon (waypoints by los or ilos; Hp at most 32)"),
      map("mpc.offset_free")
          .optional_none("off")
          .eg("-")
          .means("offset-free MPC: an estimate of the crab angle, so the course is steered to the reference"),
      boolean("mpc.offset_free.enabled")
          .or_when_map_absent("false")
          .eg("false")
          .means("estimate and use the crab angle"),
      number("mpc.offset_free.filter_gain")
          .range(0.001, 1)
          .optional("0.3")
          .means("first-order estimate update per tick"),
      map("mpc.ga").means("the GA of paper section 3.2.1 (Table 1: population 100, 10 generations, 0.05, 0.1)"),
      integer("mpc.ga.population").irange(2, 100000).eg("100").means("individuals per generation"),
      integer("mpc.ga.generations").irange(1, 100000).eg("10").means("generations per tick"),
      number("mpc.ga.mutation_probability").range(0, 1).eg("0.05").means("per bit (encoding real: per gene)"),
      number("mpc.ga.crossover_probability")
          .range(0, 1)
          .eg("0.1")
          .means("per pair of parents: single-point crossover on the string"),
      integer("mpc.ga.elites")
          .irange(0, 100000)
          .eg("1")
          .means("the best individuals that survive unchanged; fewer than population"),
      integer("mpc.ga.seed")
          .irange(0, INT64_MAX)
          .eg("1")
          .means("each tick draws from its own stream, mixed from this and the tick"),
      choice("mpc.ga.encoding", {"binary", "real"})
          .eg("binary")
          .means("binary: the paper's encoded strings; real: a double per move"),
      integer("mpc.ga.bits_per_gene")
          .irange(2, 30)
          .when("mpc.ga.encoding", kBinary)
          .eg("12")
          .means("a move in [-limit, limit] in 2^bits steps"),
      boolean("mpc.ga.gray_code")
          .when("mpc.ga.encoding", kBinary)
          .eg("true")
          .means("a move's string is the Gray code of its step: one bit between neighbours"),
      choice("mpc.ga.selection", {"roulette", "sus", "tournament"})
          .eg("sus")
          .means("roulette, sus (stochastic universal sampling): the paper's two; tournament: binary, on the cost"),
      choice("mpc.ga.fitness", {"inverse", "window"})
          .when("mpc.ga.selection", {"roulette", "sus"})
          .eg("inverse")
          .means("the wheel's share of a string: inverse (1 / J) | window (worst J - J)"),
      map("mpc.ga.first_generation")
          .optional_none("random individuals only (the paper)")
          .means("the first generation: random, plus the individuals below"),
      boolean("mpc.ga.first_generation.hold")
          .optional("false")
          .eg("true")
          .means("the rudder in place, held over the control horizon"),
      boolean("mpc.ga.first_generation.zero").optional("false").eg("true").means("the rudder neutral"),
      boolean("mpc.ga.first_generation.previous_plan")
          .optional("false")
          .means("the last tick's plan shifted (depends on history: a restarted MPC answers differently)"),
  };
}

}  // namespace auv::params
