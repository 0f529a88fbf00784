// wsan/core/random.hpp — seeded, platform-independent random numbers.
//
// Every random run in wsan is reproducible from one 64-bit seed on any standard library:
// std::mt19937_64 is specified bit-exactly by the C++ standard, but std::uniform_real_distribution
// and friends are not, so the conversions below are written out here.
#pragma once

#include <cmath>    // std::log
#include <cstdint>  // std::uint64_t
#include <random>   // std::mt19937_64

namespace wsan {

/// A seeded generator with portable conversions. Copyable (copies continue the same stream).
class rng {
public:
  explicit rng(std::uint64_t seed) : engine_(seed) {}

  /// Raw 64 random bits.
  std::uint64_t bits() { return engine_(); }

  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  /// Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform01(); }

  /// Uniform integer in [0, n), n > 0, without modulo bias (rejection).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
    std::uint64_t x = engine_();
    while (x >= limit) x = engine_();
    return x % n;
  }

  /// Exponential with the given mean (> 0), by inversion.
  double exponential(double mean) { return -mean * std::log(1.0 - uniform01()); }

  /// True with probability p.
  bool bernoulli(double p) { return uniform01() < p; }

  /// Normal(mean, sigma) by Box–Muller (two uniforms per draw; portable, unlike std::normal_distribution).
  double normal(double mean, double sigma) {
    const double u1 = 1.0 - uniform01(), u2 = uniform01();  // u1 in (0, 1]
    return mean + sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586476925 * u2);
  }

  /// Derives an independent stream for sub-task `k` (splitmix64 of seed and k).
  static std::uint64_t derive(std::uint64_t seed, std::uint64_t k) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (k + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

private:
  std::mt19937_64 engine_;
};

}  // namespace wsan
