#pragma once
// Random numbers that come out the same on every machine, for everything ajar draws from a seed
// (random mechanisms, a suite's perturbations, the simulated sensor noise). The generator is
// std::mt19937_64, whose output sequence the C++ standard fixes; its outputs become doubles by
// ajar's own rule (the standard library's distributions differ between implementations).
#include <cstdint>
#include <random>

namespace ajar::scenario {

/// The portable generator: std::mt19937_64 seeded with `seed`, and the exactly specified mapping
/// to doubles described above.
class PortableRandom {
 public:
  explicit PortableRandom(std::uint64_t seed) : engine_(seed) {}
  /// (x >> 11) * 2^-53 for the next 64-bit output x: a multiple of 2^-53 in [0, 1).
  double Uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// min + (max - min) * Uniform01(): in [min, max] (max itself only by rounding).
  double Uniform(double min, double max) { return min + (max - min) * Uniform01(); }
  /// Uniform01() < p.
  bool Bernoulli(double p) { return Uniform01() < p; }
  /// A standard normal draw by Box-Muller from two Uniform01() draws (uses log, sqrt and cos: on
  /// another libm the last bit may differ).
  double Gaussian();

 private:
  std::mt19937_64 engine_;
};

}  // namespace ajar::scenario
