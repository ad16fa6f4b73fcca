// The genetic algorithm of the paper (section 3.2.1, Table 1) for the MPC move sequence.
// Real-coded: an individual is the Hc rudder moves, each gene within [-u_max, u_max].
// Per generation: elites copied unchanged; parents chosen by binary tournament; single-point
// crossover with the crossover probability; each gene replaced by a uniform random value with the
// mutation probability. Every operator keeps genes inside the bounds.
#pragma once

#include <cstdint>
#include <vector>

#include "auv/common/mission_config.hpp"
#include "auv/common/random.hpp"
#include "mpc_problem.hpp"

namespace auv::mpc {

struct GaResult {
  std::vector<double> u;  // best move sequence found (size hc)
  double cost = 0;
  int evaluations = 0;
  std::vector<double> best_cost_per_generation;  // index 0: initial population
};

class GaOptimizer {
 public:
  explicit GaOptimizer(const GaParams& params) : p_(params) {}
  // seed: the tick's stream (the caller mixes the mission seed with the tick), so a tick's answer
  // does not depend on how many ticks came before. initial: optional individuals to start from
  // (e.g. the previous solution shifted: warm start); the rest of the population is random.
  GaResult solve(const MpcProblem& problem, std::uint64_t seed,
                 const std::vector<std::vector<double>>& initial = {}) const;

 private:
  GaParams p_;
};

}  // namespace auv::mpc
