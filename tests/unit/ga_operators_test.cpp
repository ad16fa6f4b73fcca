// The GA's operators one by one: Gray code, the binary coding of a move, single-point crossover,
// the two mutations, the fitnesses, and the three selections.
//
// Statistical tests draw enough samples that a correct operator fails with negligible probability:
// a count of D independent draws with probability p is binomial, mean D p, standard deviation
// sigma = sqrt(D p (1 - p)); the bound is 5 sigma (two-sided probability 5.7e-7 under the normal
// approximation, which is accurate here since every D p and D (1 - p) is in the thousands). The
// seeds are fixed, so a run is reproducible either way.
#include <gtest/gtest.h>

#include <algorithm>
#include <bitset>
#include <cmath>
#include <numeric>
#include <vector>

#include "auv/common/random.hpp"
#include "ga_operators.hpp"

using namespace auv;
using namespace auv::mpc::ga;

namespace {

double five_sigma(double draws, double p) { return 5.0 * std::sqrt(draws * p * (1.0 - p)); }

// The string of `genes` genes of `bits` bits, gene 0 first, most significant bit first.
std::vector<int> string_bits(const std::uint32_t* genes, int count, int bits) {
  std::vector<int> out;
  for (int k = 0; k < count; ++k)
    for (int b = bits - 1; b >= 0; --b) out.push_back(static_cast<int>((genes[k] >> b) & 1u));
  return out;
}

}  // namespace

TEST(GrayCode, RoundTripsAndNeighboursDifferInOneBit) {
  for (std::uint32_t c = 0; c < 4096; ++c) {
    ASSERT_EQ(gray_decode(gray_encode(c)), c);
    if (c > 0) {
      EXPECT_EQ(std::bitset<32>(gray_encode(c) ^ gray_encode(c - 1)).count(), 1u) << c;
    }
  }
  EXPECT_EQ(gray_decode(gray_encode(0xFFFFFFFFu)), 0xFFFFFFFFu);
}

TEST(GeneCoding, DecodesEvenlyFromTheLowerToTheUpperBound) {
  for (const bool gray : {false, true}) {
    GeneCoding c;
    c.bits = 12;
    c.gray = gray;
    c.lo = -0.4363;
    c.hi = 0.4363;
    const std::uint32_t lo_string = gray ? gray_encode(0) : 0, hi_string = gray ? gray_encode(4095) : 4095;
    EXPECT_EQ(c.decode(lo_string), c.lo);
    EXPECT_EQ(c.decode(hi_string), c.hi);  // exactly: the limit is reachable
    for (std::uint32_t code = 0; code < 4096; ++code) {
      const std::uint32_t s = gray ? gray_encode(code) : code;
      const double u = c.decode(s);
      ASSERT_GE(u, c.lo);
      ASSERT_LE(u, c.hi);
      EXPECT_NEAR(u, c.lo + code * (c.hi - c.lo) / 4095.0, 1e-15);
      EXPECT_EQ(c.encode(u), s);  // every string decodes to a value that encodes back to it
    }
  }
}

TEST(GeneCoding, EncodesToTheNearestCodeAndClamps) {
  GeneCoding c;
  c.bits = 10;
  c.lo = -1;
  c.hi = 1;
  Random rng(5);
  for (int t = 0; t < 10000; ++t) {
    const double u = rng.uniform(-1, 1);
    EXPECT_LE(std::abs(c.decode(c.encode(u)) - u), 0.5 * c.step() + 1e-15);
  }
  EXPECT_EQ(c.encode(-7.0), 0u);
  EXPECT_EQ(c.encode(7.0), c.max_code());
}

TEST(SinglePointCrossover, SwapsTheStringsTailAtEveryCutPoint) {
  Random rng(3);
  const int genes = 3, bits = 12, length = genes * bits;
  for (int cut = 1; cut < length; ++cut) {
    std::uint32_t a[genes], b[genes];
    for (int k = 0; k < genes; ++k) {
      a[k] = static_cast<std::uint32_t>(rng.next() >> 52);
      b[k] = static_cast<std::uint32_t>(rng.next() >> 52);
    }
    const std::vector<int> sa = string_bits(a, genes, bits), sb = string_bits(b, genes, bits);
    single_point_crossover(a, b, genes, bits, cut);
    const std::vector<int> ca = string_bits(a, genes, bits), cb = string_bits(b, genes, bits);
    for (int i = 0; i < length; ++i) {
      EXPECT_EQ(ca[i], i < cut ? sa[i] : sb[i]) << "cut " << cut << " bit " << i;
      EXPECT_EQ(cb[i], i < cut ? sb[i] : sa[i]) << "cut " << cut << " bit " << i;
    }
    for (int k = 0; k < genes; ++k) EXPECT_LE(std::max(a[k], b[k]), 4095u);  // no bit beyond a gene
  }
}

TEST(SinglePointCrossover, SwapsRealGenesFromTheCut) {
  for (int cut = 1; cut < 3; ++cut) {
    double a[3] = {1, 2, 3}, b[3] = {-1, -2, -3};
    single_point_crossover(a, b, 3, cut);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(a[k], k < cut ? k + 1.0 : -(k + 1.0));
      EXPECT_EQ(b[k], k < cut ? -(k + 1.0) : k + 1.0);
    }
  }
}

TEST(BitFlips, EachBitFlipsWithTheMutationProbabilityIndependently) {
  // Per position: flipped in a binomial number of the mutations. Pairs: two given positions flip
  // together with probability p^2 (independence), for the pairs within a gene and across genes.
  // And the whole string is left unchanged with probability (1 - p)^36.
  const int genes = 3, bits = 12, length = genes * bits, rounds = 400000;
  const double p = 0.05;
  BitFlips flips(p, genes, bits);
  EXPECT_EQ(flips.length(), length);
  Random rng(17);
  std::vector<double> per_bit(length, 0);
  double both_in_gene = 0, both_across = 0, untouched = 0;
  for (int t = 0; t < rounds; ++t) {
    std::uint32_t g[genes] = {0, 0, 0};
    flips.mutate(g, rng);
    const std::vector<int> s = string_bits(g, genes, bits);
    for (int i = 0; i < length; ++i) per_bit[i] += s[i];
    both_in_gene += s[3] && s[4];
    both_across += s[5] && s[30];
    untouched += g[0] == 0 && g[1] == 0 && g[2] == 0;
    for (int k = 0; k < genes; ++k) ASSERT_LE(g[k], 4095u);  // no flip beyond a gene's bits
  }
  for (int i = 0; i < length; ++i) EXPECT_NEAR(per_bit[i], rounds * p, five_sigma(rounds, p)) << "bit " << i;
  EXPECT_NEAR(both_in_gene, rounds * p * p, five_sigma(rounds, p * p));
  EXPECT_NEAR(both_across, rounds * p * p, five_sigma(rounds, p * p));
  const double q = std::pow(1 - p, length);
  EXPECT_NEAR(untouched, rounds * q, five_sigma(rounds, q));
}

TEST(BitFlips, ProbabilitiesZeroAndOneAreExact) {
  Random rng(1);
  BitFlips never(0.0, 3, 12), always(1.0, 3, 12);
  for (int t = 0; t < 1000; ++t) {
    std::uint32_t a[3] = {5, 6, 7}, b[3] = {0, 4095, 1};
    never.mutate(a, rng);
    always.mutate(b, rng);
    EXPECT_EQ(a[0], 5u);
    EXPECT_EQ(a[1], 6u);
    EXPECT_EQ(a[2], 7u);
    EXPECT_EQ(b[0], 4095u);  // every bit flipped
    EXPECT_EQ(b[1], 0u);
    EXPECT_EQ(b[2], 4094u);
  }
}

TEST(BitFlips, ManyFlipsStayDistinct) {
  // At p = 0.5 on 24 bits the count is often beyond the branch-free eight, and repeats among the
  // drawn positions are common: the per-bit rate must still be exactly p.
  const int rounds = 200000;
  BitFlips flips(0.5, 2, 12);
  Random rng(19);
  std::vector<double> per_bit(24, 0);
  for (int t = 0; t < rounds; ++t) {
    std::uint32_t g[2] = {0, 0};
    flips.mutate(g, rng);
    const std::vector<int> s = string_bits(g, 2, 12);
    for (int i = 0; i < 24; ++i) per_bit[i] += s[i];
  }
  for (int i = 0; i < 24; ++i) EXPECT_NEAR(per_bit[i], rounds * 0.5, five_sigma(rounds, 0.5)) << "bit " << i;
}

TEST(Mutation, UniformResetStaysInTheBoundsAtTheRate) {
  Random rng(29);
  const int rounds = 200000;
  double genes[3] = {0.1, -0.1, 0.0}, reset = 0;
  for (int t = 0; t < rounds; ++t) {
    const double before[3] = {genes[0], genes[1], genes[2]};
    mutate_real(genes, 3, 0.05, -0.4, 0.4, rng);
    for (int k = 0; k < 3; ++k) {
      ASSERT_GE(genes[k], -0.4);
      ASSERT_LT(genes[k], 0.4);
      reset += genes[k] != before[k];
    }
  }
  EXPECT_NEAR(reset, 3.0 * rounds * 0.05, five_sigma(3.0 * rounds, 0.05));
}

TEST(Fitness, InverseAndWindow) {
  const double cost[4] = {0.5, 2.0, 0.0, 1.0};
  double f[4];
  inverse_fitness(cost, 4, f);
  EXPECT_DOUBLE_EQ(f[0], 2.0);
  EXPECT_DOUBLE_EQ(f[1], 0.5);
  EXPECT_DOUBLE_EQ(f[2], 1e300);  // a cost of 0: the largest share, still finite
  EXPECT_DOUBLE_EQ(f[3], 1.0);
  window_fitness(cost, 4, f);
  EXPECT_DOUBLE_EQ(f[0], 1.5);
  EXPECT_DOUBLE_EQ(f[1], 0.0);
  EXPECT_DOUBLE_EQ(f[2], 2.0);
  EXPECT_DOUBLE_EQ(f[3], 1.0);
}

namespace {
const std::vector<double> kFitness = {0.0, 1.0, 2.5, 0.0, 4.0, 0.5, 12.0, 0.0};
}

TEST(RouletteWheel, SelectsInProportionToFitness) {
  Wheel w;
  w.build(kFitness.data(), static_cast<int>(kFitness.size()));
  Random rng(31);
  const int draws = 1000000;
  std::vector<double> count(kFitness.size(), 0);
  for (int d = 0; d < draws; ++d) ++count[w.spin(rng)];
  const double total = std::accumulate(kFitness.begin(), kFitness.end(), 0.0);
  for (std::size_t i = 0; i < kFitness.size(); ++i) {
    const double p = kFitness[i] / total;
    if (p == 0) {
      EXPECT_EQ(count[i], 0) << i;  // an empty slot is never selected
    } else {
      EXPECT_NEAR(count[i], draws * p, five_sigma(draws, p)) << i;
    }
  }
}

TEST(RouletteWheel, AllZeroFitnessSelectsUniformly) {
  const std::vector<double> zero(5, 0.0);
  Wheel w;
  w.build(zero.data(), 5);
  Random rng(37);
  const int draws = 500000;
  std::vector<double> count(5, 0);
  for (int d = 0; d < draws; ++d) ++count[w.spin(rng)];
  for (double c : count) EXPECT_NEAR(c, draws * 0.2, five_sigma(draws, 0.2));
}

TEST(StochasticUniversalSampling, CountsAreTheExpectedCountRoundedDownOrUp) {
  // SUS's defining property: each individual is chosen floor(e) or ceil(e) times, e = N f / sum,
  // on every call (not only on average); and on average exactly e (a pointer offset uniform over
  // one spacing). The mean over M calls of a count that is floor(e) or floor(e) + 1 has standard
  // deviation at most 0.5 / sqrt(M): bound 5 * 0.5 / sqrt(M).
  Random rng(41);
  Wheel w;
  const int n = static_cast<int>(kFitness.size()), count = 100, calls = 20000;
  w.build(kFitness.data(), n);
  const double total = std::accumulate(kFitness.begin(), kFitness.end(), 0.0);
  std::vector<double> mean(n, 0);
  std::vector<int> out(count);
  for (int c = 0; c < calls; ++c) {
    w.universal(count, rng, out.data());
    std::vector<int> k(n, 0);
    for (int i : out) ++k[i];
    for (int i = 0; i < n; ++i) {
      const double e = count * kFitness[i] / total;
      ASSERT_GE(k[i], std::floor(e - 1e-9)) << "individual " << i;
      ASSERT_LE(k[i], std::ceil(e + 1e-9)) << "individual " << i;
      mean[i] += k[i] / static_cast<double>(calls);
    }
  }
  for (int i = 0; i < n; ++i) EXPECT_NEAR(mean[i], count * kFitness[i] / total, 2.5 / std::sqrt(calls)) << i;
}

TEST(StochasticUniversalSampling, ShufflesTheParents) {
  // Unshuffled, SUS lists an individual's copies side by side; shuffled, a copy of individual 6
  // (12 of 20 of the wheel: 60 of 100 parents) is followed by another at the rate 59/99, not ~1.
  Random rng(43);
  Wheel w;
  w.build(kFitness.data(), static_cast<int>(kFitness.size()));
  std::vector<int> out(100);
  double followed = 0, sixes = 0;
  for (int c = 0; c < 2000; ++c) {
    w.universal(100, rng, out.data());
    for (int i = 0; i + 1 < 100; ++i)
      if (out[i] == 6) {
        ++sixes;
        followed += out[i + 1] == 6;
      }
  }
  EXPECT_NEAR(followed / sixes, 59.0 / 99.0, 0.02);  // about 1.2e5 pairs: sigma ~0.0015
}

TEST(BinaryTournament, SelectsRankRWithProbabilityFromTheRank) {
  // Two draws with replacement; the better wins. For distinct costs, the individual of rank r
  // (0 = best) of n wins with probability ((n - r)^2 - (n - r - 1)^2) / n^2.
  const int n = 10, draws = 1000000;
  double cost[n];
  for (int i = 0; i < n; ++i) cost[i] = (i * 7) % n;  // a permutation: rank of individual i is cost[i]
  Random rng(47);
  std::vector<double> count(n, 0);
  for (int d = 0; d < draws; ++d) ++count[binary_tournament(cost, n, rng)];
  for (int i = 0; i < n; ++i) {
    const double r = cost[i], p = ((n - r) * (n - r) - (n - r - 1) * (n - r - 1)) / (n * n);
    EXPECT_NEAR(count[i], draws * p, five_sigma(draws, p)) << i;
  }
}
