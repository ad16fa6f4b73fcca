// The genetic operators of the GA (paper section 3.2.1), one function each so that each can be
// tested on its own: the binary coding of a rudder move (plain or Gray), single-point crossover on
// the string, bit-flip and uniform-reset mutation, the windowed fitness, and the three selections
// (roulette wheel, stochastic universal sampling, binary tournament).
#pragma once

#include <cstdint>
#include <vector>

#include "auv/common/random.hpp"

namespace auv::mpc::ga {

// Reflected binary Gray code: neighbouring codes differ in one bit.
inline std::uint32_t gray_encode(std::uint32_t b) { return b ^ (b >> 1); }
std::uint32_t gray_decode(std::uint32_t g);

// A move u in [lo, hi] as a bits-bit string: code 0 is lo, code 2^bits - 1 is hi, evenly spaced in
// between (resolution (hi - lo) / (2^bits - 1)); with gray, the string is the Gray code of the code.
struct GeneCoding {
  int bits = 12;
  bool gray = false;
  double lo = -1, hi = 1;

  std::uint32_t max_code() const { return (std::uint32_t{1} << bits) - 1; }
  double step() const { return (hi - lo) / static_cast<double>(max_code()); }
  double decode(std::uint32_t string) const {
    const std::uint32_t code = gray ? gray_decode(string) : string;
    return code == max_code() ? hi : lo + step() * static_cast<double>(code);
  }
  // The string of the code nearest u (u clamped into [lo, hi] first).
  std::uint32_t encode(double u) const;
};

// Single-point crossover of two strings of `genes` genes of `bits` bits each, gene 0 first and the
// most significant bit of a gene first: the bits at positions >= cut (1 <= cut < genes * bits) are
// swapped between a and b.
void single_point_crossover(std::uint32_t* a, std::uint32_t* b, int genes, int bits, int cut);
// The same on real genes: genes at index >= cut (1 <= cut < genes) are swapped.
void single_point_crossover(double* a, double* b, int genes, int cut);

// Bernoulli(p) bits, 64 at a time, from the binary expansion of p rounded to a multiple of 2^-16
// (p = 0.05 becomes 3277/65536 = 0.0500031): a word is built from the least significant bit of p's
// expansion up, OR-ing in a fresh random word for a 1 and AND-ing for a 0, so each of its bits is 1
// with exactly that probability, independently, at 16 draws per 64 bits instead of 64.
class BernoulliBits {
 public:
  explicit BernoulliBits(double p);
  // The next n (1..32) bits of the stream, as the low bits of the result.
  std::uint32_t take(int n, Random& rng);
  double probability() const { return static_cast<double>(threshold_) / 65536.0; }

 private:
  std::uint64_t word(Random& rng) const;
  std::uint32_t threshold_;  // p * 2^16, rounded
  std::uint64_t buffer_ = 0;
  int available_ = 0;
};

// Bit-flip mutation: every bit of every gene flipped with the stream's probability.
void mutate_bits(std::uint32_t* genes, int count, int bits, BernoulliBits& flips, Random& rng);
// Uniform-reset mutation of real genes: each replaced, with probability p, by a value uniform in [lo, hi].
void mutate_real(double* genes, int count, double p, double lo, double hi, Random& rng);

// Fitness to maximise from the costs (>= 0) of one generation, for the wheel selections:
// inverse: 1 / cost (a cost of 0 counts as 1e-300), the share of an individual on the wheel is
// that of its cost's reciprocal, so selection presses harder as the costs get smaller;
// window: worst cost of the generation - cost (invariant to adding a constant to the cost; the
// worst individual gets 0, a generation of equal costs gets 0 everywhere).
void inverse_fitness(const double* cost, int n, double* fitness);
void window_fitness(const double* cost, int n, double* fitness);

// The wheel of the roulette and of stochastic universal sampling: individual i owns a slot of
// width fitness_i (>= 0). A wheel whose fitnesses are all 0 selects uniformly.
class Wheel {
 public:
  // No allocation after the first build for a given n.
  void build(const double* fitness, int n);
  // Roulette-wheel selection (RWS): one independent draw, individual i with probability
  // fitness_i / sum. O(1) expected: a guide table points into the cumulative sums.
  int spin(Random& rng) const;
  // Stochastic universal sampling (SUS): count equally spaced pointers on the wheel with one random
  // offset, so individual i is chosen floor or ceil of count * fitness_i / sum times. The result
  // is shuffled so that consecutive parents are not copies of one individual.
  void universal(int count, Random& rng, int* out) const;

 private:
  int n_ = 0, last_ = 0;  // last_: the last individual with a non-empty slot
  double total_ = 0;
  std::vector<double> cumulative_;
  std::vector<int> guide_;  // guide_[b]: the first individual whose slot reaches b * total / n
};

// Binary tournament: two individuals drawn with replacement, the lower cost wins (a tie: the first).
inline int binary_tournament(const double* cost, int n, Random& rng) {
  const int a = static_cast<int>(rng.below(static_cast<std::uint32_t>(n)));
  const int b = static_cast<int>(rng.below(static_cast<std::uint32_t>(n)));
  return cost[a] <= cost[b] ? a : b;
}

}  // namespace auv::mpc::ga
