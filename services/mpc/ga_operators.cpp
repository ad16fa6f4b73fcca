#include "ga_operators.hpp"

#include <algorithm>
#include <cmath>

namespace auv::mpc::ga {

std::uint32_t gray_decode(std::uint32_t g) {
  for (int shift = 1; shift < 32; shift <<= 1) g ^= g >> shift;
  return g;
}

std::uint32_t GeneCoding::encode(double u) const {
  const double x = (std::clamp(u, lo, hi) - lo) / (hi - lo) * static_cast<double>(max_code());
  const auto code = static_cast<std::uint32_t>(std::min(std::lround(x), static_cast<long>(max_code())));
  return gray ? gray_encode(code) : code;
}

void single_point_crossover(std::uint32_t* a, std::uint32_t* b, int genes, int bits, int cut) {
  const int gene = cut / bits, offset = cut % bits;  // the cut falls after `offset` bits of `gene`
  int first_whole = gene;
  if (offset > 0) {
    const std::uint32_t low = (std::uint32_t{1} << (bits - offset)) - 1;  // the gene's bits after the cut
    const std::uint32_t da = a[gene] & low, db = b[gene] & low;
    a[gene] = (a[gene] & ~low) | db;
    b[gene] = (b[gene] & ~low) | da;
    first_whole = gene + 1;
  }
  for (int k = first_whole; k < genes; ++k) std::swap(a[k], b[k]);
}

void single_point_crossover(double* a, double* b, int genes, int cut) {
  for (int k = cut; k < genes; ++k) std::swap(a[k], b[k]);
}

BernoulliBits::BernoulliBits(double p)
    : threshold_(static_cast<std::uint32_t>(std::lround(std::clamp(p, 0.0, 1.0) * 65536.0))) {}

std::uint64_t BernoulliBits::word(Random& rng) const {
  if (threshold_ == 0) return 0;
  if (threshold_ >= 65536) return ~std::uint64_t{0};
  // From the least significant set bit of the threshold up: OR for a 1, AND for a 0. Below it the
  // word would stay 0 (AND of 0), so those draws are skipped.
  int j = 0;
  while (!((threshold_ >> j) & 1u)) ++j;
  std::uint64_t m = 0;
  for (; j < 16; ++j) m = ((threshold_ >> j) & 1u) ? (m | rng.next()) : (m & rng.next());
  return m;
}

std::uint32_t BernoulliBits::take(int n, Random& rng) {
  if (available_ >= n) {
    const std::uint32_t out = static_cast<std::uint32_t>(buffer_ & ((std::uint64_t{1} << n) - 1));
    buffer_ >>= n;
    available_ -= n;
    return out;
  }
  // What is left, then the rest from a fresh word.
  std::uint32_t out = static_cast<std::uint32_t>(buffer_);
  const int have = available_, rest = n - available_;
  buffer_ = word(rng);
  out |= static_cast<std::uint32_t>(buffer_ & ((std::uint64_t{1} << rest) - 1)) << have;
  buffer_ >>= rest;
  available_ = 64 - rest;
  return out;
}

void mutate_bits(std::uint32_t* genes, int count, int bits, BernoulliBits& flips, Random& rng) {
  for (int k = 0; k < count; ++k) genes[k] ^= flips.take(bits, rng);
}

void mutate_real(double* genes, int count, double p, double lo, double hi, Random& rng) {
  for (int k = 0; k < count; ++k)
    if (rng.uniform() < p) genes[k] = rng.uniform(lo, hi);
}

void inverse_fitness(const double* cost, int n, double* fitness) {
  for (int i = 0; i < n; ++i) fitness[i] = 1.0 / std::max(cost[i], 1e-300);
}

void window_fitness(const double* cost, int n, double* fitness) {
  const double worst = *std::max_element(cost, cost + n);
  for (int i = 0; i < n; ++i) fitness[i] = worst - cost[i];
}

void Wheel::build(const double* fitness, int n) {
  n_ = n;
  cumulative_.resize(n);
  guide_.resize(n);
  total_ = 0;
  for (int i = 0; i < n; ++i) cumulative_[i] = (total_ += fitness[i]);
  // The first individual whose cumulative sum reaches the total: slots after it are empty.
  last_ = static_cast<int>(std::lower_bound(cumulative_.begin(), cumulative_.end(), total_) - cumulative_.begin());
  int i = 0;
  for (int b = 0; b < n; ++b) {
    const double x = total_ * b / n;
    while (i < last_ && cumulative_[i] <= x) ++i;
    guide_[b] = i;
  }
}

int Wheel::spin(Random& rng) const {
  if (!(total_ > 0)) return static_cast<int>(rng.below(static_cast<std::uint32_t>(n_)));
  const double u = rng.uniform(), x = u * total_;
  // The slot [cumulative[i-1], cumulative[i]) holding x; empty slots never do, and an x rounded
  // up to the total falls in the last non-empty slot.
  int i = guide_[std::min(static_cast<int>(u * n_), n_ - 1)];
  while (i > 0 && cumulative_[i - 1] > x) --i;  // the guide's bucket edge rounded past x
  while (i < last_ && cumulative_[i] <= x) ++i;
  return i;
}

void Wheel::universal(int count, Random& rng, int* out) const {
  if (!(total_ > 0)) {
    for (int c = 0; c < count; ++c) out[c] = static_cast<int>(rng.below(static_cast<std::uint32_t>(n_)));
    return;
  }
  const double spacing = total_ / count, start = rng.uniform() * spacing;
  int i = 0;
  for (int c = 0; c < count; ++c) {
    const double pointer = start + spacing * c;
    while (i < last_ && cumulative_[i] <= pointer) ++i;
    out[c] = i;
  }
  for (int c = count - 1; c > 0; --c)  // Fisher-Yates
    std::swap(out[c], out[rng.below(static_cast<std::uint32_t>(c + 1))]);
}

}  // namespace auv::mpc::ga
