#pragma once

// Deterministic random numbers. The standard library's distributions are implementation-defined,
// so the project draws with its own: the same seed gives the same numbers on every platform and
// for any thread count (streams are derived from seeds, never shared between threads).

#include <cstdint>
#include <initializer_list>
#include <string_view>

namespace sfnn {

// One step of SplitMix64 (Steele, Lea, Flood 2014): a strong 64-bit mixer.
std::uint64_t splitmix64(std::uint64_t& state);
// Stateless mix of one value (a single SplitMix64 output for that state).
std::uint64_t mix64(std::uint64_t value);

// A seed for one stream, derived from a run seed and the names that identify the stream,
// e.g. derive_seed(run_seed, {"girder_b", "base0", "start7", "RAND"}).
std::uint64_t derive_seed(std::uint64_t run_seed, std::initializer_list<std::string_view> parts);
// A seed for stream `index` (a pixel, a trial) under `seed`.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index);

// xoshiro256** (Blackman, Vigna 2018), seeded through SplitMix64.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  std::uint64_t next_u64();
  // Uniform in [0, 1) with 53 random bits.
  double uniform();
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), without modulo bias (Lemire 2019). n must be > 0.
  std::uint64_t uniform_index(std::uint64_t n);
  bool bernoulli(double p) { return uniform() < p; }
  // Standard normal by the Box-Muller transform (two uniforms per draw, no cached state).
  double normal();
  double normal(double mean, double sd) { return mean + sd * normal(); }

 private:
  std::uint64_t s_[4];
};

}  // namespace sfnn
