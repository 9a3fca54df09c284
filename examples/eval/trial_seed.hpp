#pragma once
// Reproducible per-trial randomness: trial i of a family draws from its own
// generator, seeded from (base seed, family name, i) only, so a trial is the
// same run whatever --jobs, --shard or the order trials finish in. The
// generator (splitmix64) and the mapping to doubles are spelled out here
// rather than taken from <random>, whose distributions differ between
// standard libraries.

#include <cstdint>
#include <string_view>

namespace soccerbiped::eval {

class TrialRng {
 public:
  explicit TrialRng(std::uint64_t state) : state_(state) {}

  /// The next 64 random bits (splitmix64).
  std::uint64_t next();
  /// Uniform in [0, 1), 53 bits.
  double uniform01();
  /// Uniform in [lower, upper); exactly `lower` when the two are equal.
  double uniform(double lower, double upper);

 private:
  std::uint64_t state_;
};

/// splitmix64's output function: a bijective mix of 64 bits.
std::uint64_t mix64(std::uint64_t x);

/// The generator of trial `index` of `family` in a run with `base_seed`.
TrialRng trial_rng(std::uint64_t base_seed, std::string_view family, std::uint64_t index);

}  // namespace soccerbiped::eval
