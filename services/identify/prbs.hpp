// The test signal of the identification experiment: a seeded pseudo-random binary sequence.
// Pure computation: no I/O.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace auv::identify {

// A random binary sequence of +amplitude / -amplitude, clocked every min_hold_samples samples: at
// the start of each block of min_hold_samples samples a fair coin (auv::Random, seeded) chooses the
// level, which is held for the whole block. So every level is held for a whole number of blocks
// (at least min_hold_samples samples; only the last run can be cut short by the end of the record),
// the mean hold is 2 blocks, and the spectrum is that of a PRBS of clock period min_hold_samples * T:
// flat from DC to about 1 / (3 * min_hold_samples * T), first zero at 1 / (min_hold_samples * T).
// The same seed gives the same sequence on every machine.
// Throws std::invalid_argument when amplitude is not finite and > 0 or min_hold_samples < 1.
std::vector<double> prbs(std::size_t samples, double amplitude, int min_hold_samples, std::uint64_t seed);

}  // namespace auv::identify
