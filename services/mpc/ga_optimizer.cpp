#include "ga_optimizer.hpp"

#include <algorithm>
#include <numeric>

namespace auv::mpc {

GaResult GaOptimizer::solve(const MpcProblem& prob, std::uint64_t seed,
                            const std::vector<std::vector<double>>& initial) const {
  Random rng(seed);
  const int n = p_.population, g = prob.hc;
  const double lo = -prob.u_max, hi = prob.u_max;
  // Flat storage: individual i's genes at [i*g, (i+1)*g).
  std::vector<double> pop(static_cast<std::size_t>(n) * g), next(pop.size()), fit(n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < g; ++k) {
      double v;
      if (i < static_cast<int>(initial.size()) && k < static_cast<int>(initial[i].size()))
        v = std::clamp(initial[i][k], lo, hi);
      else
        v = rng.uniform(lo, hi);
      pop[i * g + k] = v;
    }

  GaResult res;
  res.u.assign(g, 0.0);
  std::vector<int> order(n);
  auto evaluate = [&]() {
    for (int i = 0; i < n; ++i) fit[i] = cost(prob, &pop[i * g]);
    res.evaluations += n;
    std::iota(order.begin(), order.end(), 0);
    std::partial_sort(order.begin(), order.begin() + std::max(1, p_.elites), order.end(),
                      [&](int a, int b) { return fit[a] < fit[b]; });
    const int best = order[0];
    if (res.best_cost_per_generation.empty() || fit[best] < res.cost) {
      res.cost = fit[best];
      std::copy(&pop[best * g], &pop[best * g] + g, res.u.begin());
    }
    res.best_cost_per_generation.push_back(res.cost);
  };
  auto tournament = [&]() {
    const int a = static_cast<int>(rng.below(n)), b = static_cast<int>(rng.below(n));
    return fit[a] <= fit[b] ? a : b;
  };

  evaluate();
  for (int gen = 0; gen < p_.generations; ++gen) {
    int filled = 0;
    for (; filled < p_.elites; ++filled)
      std::copy(&pop[order[filled] * g], &pop[order[filled] * g] + g, &next[filled * g]);
    while (filled < n) {
      const int pa = tournament(), pb = tournament();
      double* c1 = &next[filled * g];
      double* c2 = filled + 1 < n ? &next[(filled + 1) * g] : nullptr;
      std::copy(&pop[pa * g], &pop[pa * g] + g, c1);
      if (c2) std::copy(&pop[pb * g], &pop[pb * g] + g, c2);
      if (c2 && g > 1 && rng.uniform() < p_.crossover_probability) {
        const int cut = 1 + static_cast<int>(rng.below(static_cast<std::uint32_t>(g - 1)));
        for (int k = cut; k < g; ++k) std::swap(c1[k], c2[k]);
      }
      for (double* c : {c1, c2}) {
        if (!c) continue;
        for (int k = 0; k < g; ++k)
          if (rng.uniform() < p_.mutation_probability) c[k] = rng.uniform(lo, hi);
      }
      filled += c2 ? 2 : 1;
    }
    pop.swap(next);
    evaluate();
  }
  return res;
}

}  // namespace auv::mpc
