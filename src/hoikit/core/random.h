// The deterministic random generator of the synthetic worlds (every sim/ world and the
// stages that write them). The standard library's distributions are
// implementation-defined, so the same seed could give different images with another
// standard library; these are spelled out here (SplitMix64 state update, 53-bit
// uniform doubles, Box-Muller normals), so a seed gives byte-identical sessions
// everywhere.
//
// Two seedings of the same generator: the constructor mixes (seed, stream) through
// the SplitMix64 finaliser; FromXorSeed() combines them linearly. The hand worlds
// (sim/hand_motion, sim/hands_multiview_world) draw from FromXorSeed() streams and
// NormalUnpaired() normals; the other worlds from the constructor and Normal().
// Changing either changes the sessions a seed gives, so both are kept exactly.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace hoikit {

// SplitMix64's finaliser: a bijective 64-bit mix. Used to derive independent streams
// from (seed, stream) pairs, e.g. one stream per image and row.
inline std::uint64_t Mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// A standard normal value from 64 random bits by table lookup: 2^16 quantiles of
// N(0, 1) at the midpoints of equal-probability bins (tails cut at 4.4 sigma). Sensor
// noise needs millions of values per image; this is ~10x faster than Box-Muller and,
// once scaled to a few grey levels and rounded, indistinguishable from it.
double FastNormal(std::uint64_t bits);

class Rng {
 public:
  explicit Rng(std::uint64_t seed, std::uint64_t stream = 0)
      : state_(Mix64(seed * 0x9e3779b97f4a7c15ULL + Mix64(stream + 1))) {}

  // A generator whose SplitMix64 state starts at `state` as given (no mixing), for a
  // caller that derives its own streams.
  static Rng FromState(std::uint64_t state) {
    Rng rng(0);
    rng.state_ = state;
    return rng;
  }

  // The stream (seed, stream) with the linear seeding state = seed * phi XOR
  // (stream + 1) * c (phi = 0x9e37..., c = 0xd1b5...), without the finaliser.
  static Rng FromXorSeed(std::uint64_t seed, std::uint64_t stream) {
    Rng rng(0);
    rng.state_ = seed * 0x9e3779b97f4a7c15ULL ^ (stream + 1) * 0xd1b54a32d192ed03ULL;
    return rng;
  }

  std::uint64_t Next() {
    state_ += 0x9e3779b97f4a7c15ULL;
    return Mix64(state_);
  }
  // Uniform in [0, 1).
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Uniform integer in [0, n), n > 0 (floor of Uniform() * n).
  int Below(int n) { return static_cast<int>(Uniform() * n); }
  // Standard normal from the quantile table (see FastNormal).
  double FastNormal() { return hoikit::FastNormal(Next()); }
  // Standard normal (Box-Muller; the second value of each pair is kept).
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - Uniform();  // (0, 1]: log is finite
    const double u2 = Uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    spare_ = radius * std::sin(2.0 * std::numbers::pi * u2);
    has_spare_ = true;
    return radius * std::cos(2.0 * std::numbers::pi * u2);
  }
  // Standard normal (Box-Muller's cosine value only): two uniforms per call, no state
  // kept between calls, so it does not interleave with Normal().
  double NormalUnpaired() {
    const double u1 = 1.0 - Uniform();
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::uint64_t state_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace hoikit
