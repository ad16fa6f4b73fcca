// The genetic algorithm of the paper (section 3.2.1, Table 1) for the MPC move sequence: a simple
// GA over a population of strings, each the Hc rudder moves. Per generation: the elites copied
// unchanged; parents chosen by roulette wheel, stochastic universal sampling or binary tournament;
// single-point crossover on the string with the crossover probability; mutation (binary: each bit
// flipped, real: each gene reset uniformly, with the mutation probability). The encoding, the
// selection and the seeds of the first generation are GaParams (the operators: ga_operators.hpp).
// Every operator keeps the moves within [-u_max, u_max]; the answer is the best string evaluated.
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
  // does not depend on how many ticks came before. initial: individuals of the first generation
  // (e.g. the rudder in place held, or the previous plan shifted), encoded to the nearest string
  // and clamped into the bounds; the rest of the first generation is random.
  GaResult solve(const MpcProblem& problem, std::uint64_t seed,
                 const std::vector<std::vector<double>>& initial = {}) const;

 private:
  GaParams p_;
};

}  // namespace auv::mpc
