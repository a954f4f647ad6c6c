#pragma once
/// \file Seeded random streams. Every stream is derived from a seed and a name, never global,
/// so a result depends only on the experiment's seed (not on thread count or run order).
#include <cstdint>
#include <random>
#include <string_view>

namespace officebot {

/// A reproducible generator: the same seed gives the same numbers on every platform
/// (mt19937_64 is specified bit for bit; the distributions are our own, not std's).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : seed_(seed), engine_(seed) {}
  /// A new independent stream, a function of this stream's seed and `name` only.
  [[nodiscard]] Rng derive(std::string_view name) const;
  [[nodiscard]] Rng derive(std::uint64_t index) const;
  [[nodiscard]] std::uint64_t seed() const { return seed_; }

  std::uint64_t next() { return engine_(); }
  /// Uniform in [0, 1).
  double uniform();
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box–Muller).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

 private:
  std::uint64_t seed_;
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

/// SplitMix64 finaliser: mixes a 64-bit value.
std::uint64_t mix64(std::uint64_t x);

}  // namespace officebot
