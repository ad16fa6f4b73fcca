#include "ga_optimizer.hpp"

#include <algorithm>
#include <numeric>

#include "ga_operators.hpp"

namespace auv::mpc {
namespace {

// Real genes: a move is a double in [lo, hi]; crossover cuts between genes; mutation resets a gene.
struct RealCodec {
  using Gene = double;
  double lo, hi, mutation_probability;

  Gene random(Random& rng) const { return rng.uniform(lo, hi); }
  Gene from_value(double u) const { return std::clamp(u, lo, hi); }
  double value(Gene g) const { return g; }
  int string_length(int genes) const { return genes; }
  void crossover(Gene* a, Gene* b, int genes, int cut) const { ga::single_point_crossover(a, b, genes, cut); }
  void mutate(Gene* c, int genes, Random& rng) { ga::mutate_real(c, genes, mutation_probability, lo, hi, rng); }
};

// Binary genes: a move is a bits-bit string; crossover cuts between bits; mutation flips bits.
struct BinaryCodec {
  using Gene = std::uint32_t;
  ga::GeneCoding coding;
  ga::BitFlips flips;

  double step = coding.step();

  Gene random(Random& rng) const { return static_cast<Gene>(rng.next() >> (64 - coding.bits)); }
  Gene from_value(double u) const { return coding.encode(u); }
  double value(Gene g) const {  // coding.decode(g), with the step computed once
    const std::uint32_t code = coding.gray ? ga::gray_decode(g) : g;
    return code == coding.max_code() ? coding.hi : coding.lo + step * static_cast<double>(code);
  }
  int string_length(int genes) const { return genes * coding.bits; }
  void crossover(Gene* a, Gene* b, int genes, int cut) const {
    ga::single_point_crossover(a, b, genes, coding.bits, cut);
  }
  void mutate(Gene* c, int /*genes*/, Random& rng) { flips.mutate(c, rng); }
};

template <typename Codec>
GaResult run(const GaParams& p, Codec& codec, const MpcProblem& prob, std::uint64_t seed,
             const std::vector<std::vector<double>>& initial) {
  using Gene = typename Codec::Gene;
  Random rng(seed);
  const int n = p.population, g = prob.hc, length = codec.string_length(g);
  // Flat storage: individual i's genes at [i*g, (i+1)*g); values are the decoded moves.
  std::vector<Gene> pop(static_cast<std::size_t>(n) * g), next(pop.size());
  std::vector<double> values(pop.size()), cost(n), fitness(n);
  ga::Wheel wheel;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < g; ++k)
      pop[i * g + k] = i < static_cast<int>(initial.size()) && k < static_cast<int>(initial[i].size())
                           ? codec.from_value(initial[i][k])
                           : codec.random(rng);

  GaResult res;
  res.u.assign(g, 0.0);
  std::vector<int> order(n);
  const int elites = std::min(p.elites, n - 1);
  auto evaluate = [&]() {
    for (std::size_t j = 0; j < pop.size(); ++j) values[j] = codec.value(pop[j]);
    // Each decoded plan is repaired into the slew limit (when the problem has one) and scored as
    // repaired: every individual stands for a plan the actuator can fly.
    if (prob.du_max > 0)
      for (int i = 0; i < n; ++i) mpc::repair_slew(prob, &values[i * g]);
    for (int i = 0; i < n; ++i) cost[i] = mpc::cost(prob, &values[i * g]);
    res.evaluations += n;
    std::iota(order.begin(), order.end(), 0);
    std::partial_sort(order.begin(), order.begin() + std::max(1, elites), order.end(),
                      [&](int a, int b) { return cost[a] < cost[b]; });
    const int best = order[0];
    if (res.best_cost_per_generation.empty() || cost[best] < res.cost) {
      res.cost = cost[best];
      std::copy(&values[best * g], &values[best * g] + g, res.u.begin());
    }
    res.best_cost_per_generation.push_back(res.cost);
  };

  // Parents: the wheel selections draw a generation's parents at once, two per pair of children.
  const int pairs = (n - elites + 1) / 2;
  std::vector<int> parents(2 * static_cast<std::size_t>(pairs));
  evaluate();
  for (int gen = 0; gen < p.generations; ++gen) {
    if (p.selection != GaSelection::kTournament) {
      if (p.fitness == GaFitness::kInverse) ga::inverse_fitness(cost.data(), n, fitness.data());
      else ga::window_fitness(cost.data(), n, fitness.data());
      wheel.build(fitness.data(), n, p.selection == GaSelection::kRoulette);
      if (p.selection == GaSelection::kRoulette)
        for (int& parent : parents) parent = wheel.spin(rng);
      else wheel.universal(2 * pairs, rng, parents.data());
    }
    int filled = 0, drawn = 0;
    for (; filled < elites; ++filled)
      std::copy(&pop[order[filled] * g], &pop[order[filled] * g] + g, &next[filled * g]);
    while (filled < n) {
      int pa, pb;
      if (p.selection == GaSelection::kTournament) {
        pa = ga::binary_tournament(cost.data(), n, rng);
        pb = ga::binary_tournament(cost.data(), n, rng);
      } else {
        pa = parents[drawn];
        pb = parents[drawn + 1];
      }
      drawn += 2;
      Gene* c1 = &next[filled * g];
      Gene* c2 = filled + 1 < n ? &next[(filled + 1) * g] : nullptr;
      std::copy(&pop[pa * g], &pop[pa * g] + g, c1);
      if (c2) std::copy(&pop[pb * g], &pop[pb * g] + g, c2);
      if (c2 && length > 1 && rng.uniform() < p.crossover_probability)
        codec.crossover(c1, c2, g, 1 + static_cast<int>(rng.below(static_cast<std::uint32_t>(length - 1))));
      codec.mutate(c1, g, rng);
      if (c2) codec.mutate(c2, g, rng);
      filled += c2 ? 2 : 1;
    }
    pop.swap(next);
    evaluate();
  }
  return res;
}

}  // namespace

GaResult GaOptimizer::solve(const MpcProblem& prob, std::uint64_t seed,
                            const std::vector<std::vector<double>>& initial) const {
  const double lo = -prob.u_max, hi = prob.u_max;
  if (p_.encoding == GaEncoding::kReal) {
    RealCodec codec{lo, hi, p_.mutation_probability};
    return run(p_, codec, prob, seed, initial);
  }
  ga::GeneCoding coding;
  coding.bits = p_.bits_per_gene;
  coding.gray = p_.gray_code;
  coding.lo = lo;
  coding.hi = hi;
  BinaryCodec codec{coding, ga::BitFlips(p_.mutation_probability, prob.hc, coding.bits)};
  return run(p_, codec, prob, seed, initial);
}

}  // namespace auv::mpc
