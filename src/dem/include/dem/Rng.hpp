/**
 * @file Rng.hpp
 * @brief The project's random numbers: SplitMix64 (Steele, Lea & Flood, OOPSLA 2014; small,
 *        fast, the same sequence on every platform and compiler, unlike the standard
 *        library's distributions), with uniform and standard normal variates.  Used by
 *        insertion and the size distributions (a stream, Rng) and by the coupling's
 *        stateless random forces (splitMix64 of a key: counter-based, no state to restart).
 */
#pragma once

#include <cmath>
#include <cstdint>

namespace dem {

/// SplitMix64's state increment (2^64 over the golden ratio)
constexpr std::uint64_t kSplitMix64Increment = 0x9E3779B97F4A7C15ull;

/// SplitMix64's output for the state x: a bijective mix of 64 bits, so that consecutive
/// keys give independent-looking numbers
inline std::uint64_t splitMix64(std::uint64_t x) {
  std::uint64_t z = x + kSplitMix64Increment;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// A standard normal variate from two uniforms, u1 in (0, 1] and u2 in [0, 1) (Box-Muller,
/// one of the pair)
inline double boxMuller(double u1, double u2) {
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    const std::uint64_t z = splitMix64(s);
    s += kSplitMix64Increment;
    return z;
  }
  /// uniform on [0, 1)
  double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }
  /// standard normal (one of the Box-Muller pair per call, for a simple reproducible stream)
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return boxMuller(u1, u2);
  }
};

}  // namespace dem
