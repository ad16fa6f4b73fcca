#include "prbs.hpp"

#include <cmath>
#include <stdexcept>

#include "auv/common/random.hpp"

namespace auv::identify {

std::vector<double> prbs(std::size_t samples, double amplitude, int min_hold_samples, std::uint64_t seed) {
  if (!std::isfinite(amplitude) || amplitude <= 0)
    throw std::invalid_argument("prbs: the amplitude must be finite and > 0");
  if (min_hold_samples < 1) throw std::invalid_argument("prbs: the minimum hold must be >= 1 sample");
  Random rng(seed);
  std::vector<double> u(samples);
  const auto hold = static_cast<std::size_t>(min_hold_samples);
  for (std::size_t start = 0; start < samples; start += hold) {
    const double level = (rng.next() >> 63) != 0 ? amplitude : -amplitude;  // the top bit: a fair coin
    for (std::size_t k = start; k < samples && k < start + hold; ++k) u[k] = level;
  }
  return u;
}

}  // namespace auv::identify
