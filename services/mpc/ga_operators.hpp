// The genetic operators of the GA (paper section 3.2.1), one function each so that each can be
// tested on its own: the binary coding of a rudder move (plain or Gray), single-point crossover on
// the string, bit-flip and uniform-reset mutation, the two fitnesses (1/J, window), and the three
// selections (roulette wheel, stochastic universal sampling, binary tournament).
#pragma once

#include <cstdint>
#include <vector>

#include "auv/common/random.hpp"

namespace auv::mpc::ga {

// Reflected binary Gray code: neighbouring codes differ in one bit.
inline std::uint32_t gray_encode(std::uint32_t b) { return b ^ (b >> 1); }
inline std::uint32_t gray_decode(std::uint32_t g) {  // bit i of the code: XOR of bits >= i of g
  g ^= g >> 16;
  g ^= g >> 8;
  g ^= g >> 4;
  g ^= g >> 2;
  g ^= g >> 1;
  return g;
}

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

// The bit-flip mutation of a string of `genes` genes of `bits` bits (gene 0 first, most
// significant bit first), each bit flipped independently with probability p: drawn as the number
// of flips, binomial (length, p), by inverting its cumulative distribution with one uniform draw,
// then that many distinct positions, uniform. The same distribution as one Bernoulli draw per bit,
// at about 1 + length p draws instead of length.
class BitFlips {
 public:
  BitFlips(double p, int genes, int bits);
  void mutate(std::uint32_t* genes, Random& rng);
  int length() const { return static_cast<int>(gene_.size()); }

 private:
  std::vector<double> cdf_;          // cdf_[k] = P(flips <= k), 1 beyond the length (at least 9 entries)
  std::vector<int> gene_;            // position -> gene
  std::vector<std::uint32_t> mask_;  // position -> the bit within the gene
  std::vector<int> drawn_;           // scratch: the positions of one mutation
};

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
  // No allocation after the first build for a given n. for_spin: also the guide table of spin()
  // (universal() needs only the cumulative sums).
  void build(const double* fitness, int n, bool for_spin = true);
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
  std::vector<int> guide_;          // guide_[b]: the first individual whose slot reaches b * total / n
  mutable std::vector<int> below_;  // scratch of universal(): pointers below each slot's end
};

// Binary tournament: two individuals drawn with replacement, the lower cost wins (a tie: the first).
inline int binary_tournament(const double* cost, int n, Random& rng) {
  const int a = static_cast<int>(rng.below(static_cast<std::uint32_t>(n)));
  const int b = static_cast<int>(rng.below(static_cast<std::uint32_t>(n)));
  return cost[a] <= cost[b] ? a : b;
}

}  // namespace auv::mpc::ga
