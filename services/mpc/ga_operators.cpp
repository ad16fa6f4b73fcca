#include "ga_operators.hpp"

#include <algorithm>
#include <cmath>

namespace auv::mpc::ga {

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

BitFlips::BitFlips(double p, int genes, int bits) {
  const int length = genes * bits;
  for (int at = 0; at < length; ++at) {
    gene_.push_back(at / bits);
    mask_.push_back(std::uint32_t{1} << (bits - 1 - at % bits));
  }
  drawn_.resize(length);
  cdf_.assign(std::max<std::size_t>(static_cast<std::size_t>(length) + 1, 9), 1.0);
  p = std::clamp(p, 0.0, 1.0);
  // Binomial probabilities by the recurrence P(k+1) = P(k) (n - k) / (k + 1) p / (1 - p); at p = 1
  // every bit flips.
  double pk = std::pow(1.0 - p, length), sum = 0;
  for (int k = 0; k <= length; ++k) {
    sum += pk;
    cdf_[k] = sum;
    if (p < 1.0) pk *= static_cast<double>(length - k) / (k + 1) * p / (1.0 - p);
  }
  if (p >= 1.0) std::fill(cdf_.begin(), cdf_.begin() + length, 0.0);
  cdf_[length] = 1.0;  // rounding: the count never exceeds the length
}

void BitFlips::mutate(std::uint32_t* genes, Random& rng) {
  const double u = rng.uniform();
  // The count: the first k with u < cdf_[k]. Branch-free over the first eight (a count beyond 7 is
  // rare at GA mutation rates), then a search (cdf_[length] == 1 > u ends it).
  const double* const cdf = cdf_.data();
  int count = (u >= cdf[0]) + (u >= cdf[1]) + (u >= cdf[2]) + (u >= cdf[3]) + (u >= cdf[4]) + (u >= cdf[5]) +
              (u >= cdf[6]) + (u >= cdf[7]);
  if (count == 8)
    while (cdf[count] <= u) ++count;
  const auto length = static_cast<std::uint32_t>(gene_.size());
  int* const drawn = drawn_.data();
  for (int c = 0; c < count; ++c) {
    int at = static_cast<int>(rng.below(length));
    for (int d = 0; d < c; ++d)
      if (drawn[d] == at) {  // distinct positions: draw again on a repeat
        at = static_cast<int>(rng.below(length));
        d = -1;
      }
    drawn[c] = at;
    genes[gene_[at]] ^= mask_[at];
  }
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

void Wheel::build(const double* fitness, int n, bool for_spin) {
  n_ = n;
  cumulative_.resize(n);
  guide_.resize(n);
  below_.resize(n);
  double* const cum = cumulative_.data();
  double total = 0;
  for (int i = 0; i < n; ++i) cum[i] = (total += fitness[i]);
  total_ = total;
  // The first individual whose cumulative sum reaches the total: slots after it are empty.
  const int last = static_cast<int>(std::lower_bound(cum, cum + n, total) - cum);
  last_ = last;
  if (!for_spin) return;
  const double bucket = total / n;
  int* const guide = guide_.data();
  int i = 0;
  for (int b = 0; b < n; ++b) {
    const double x = bucket * b;
    while (i < last && cum[i] <= x) ++i;
    guide[b] = i;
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
  // Individual i is hit by the pointers start + spacing c in [cumulative[i-1], cumulative[i]): as
  // many as the pointers below cumulative[i] minus those below cumulative[i-1].
  // First every individual's count of pointers below its slot's end (independent of each other, so
  // the loop has no chain from one individual to the next), then the list.
  const double* const cum = cumulative_.data();
  const double per_spacing = count / total_;
  const int last = last_;
  int* const below = below_.data();
  for (int i = 0; i < last; ++i) {
    const double above = (cum[i] - start) * per_spacing;  // pointers below cum[i]: ceil(above)
    const int k = static_cast<int>(above);
    below[i] = std::min(k + (k < above), count);
  }
  int filled = 0;
  for (int i = 0; i < last; ++i)
    for (; filled < below[i]; ++filled) out[filled] = i;
  for (; filled < count; ++filled) out[filled] = last;
  for (int c = count - 1; c > 0; --c)  // Fisher-Yates
    std::swap(out[c], out[rng.below(static_cast<std::uint32_t>(c + 1))]);
}

}  // namespace auv::mpc::ga
