// The evolution's random numbers: xoshiro256** with our own distributions, so a run gives the
// same draws with any compiler or standard library, and its state fits in a checkpoint.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>

namespace flyer {

/// A xoshiro256** generator (Blackman and Vigna) seeded through splitmix64.
class Random {
 public:
  explicit Random(std::uint64_t seed = 1);

  /// 64 random bits.
  std::uint64_t next();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform in [lo, hi); with a corner bias, an end of the range that often.
  double uniform(double lo, double hi) {
    if (corner_ > 0.0 && chance(corner_)) return chance(0.5) ? lo : std::nextafter(hi, lo);
    return lo + (hi - lo) * uniform();
  }
  /// Makes uniform(lo, hi) return an end of its range with probability `p`: genomes at the
  /// corners of their species' ranges, for the soak tests. 0 (the default) for evolution.
  void set_corner_bias(double p) { corner_ = p; }
  /// Uniform integer in [0, n) (n > 0), without modulo bias.
  std::uint64_t below(std::uint64_t n);
  /// Uniform integer in [lo, hi].
  int between(int lo, int hi) {
    return lo + static_cast<int>(below(static_cast<std::uint64_t>(hi - lo + 1)));
  }
  /// True with probability p.
  bool chance(double p) { return uniform() < p; }
  /// Standard normal (Box-Muller, one value per call).
  double normal();

  /// A generator for a sub-stream, derived from this one's next output and `salt`.
  Random split(std::uint64_t salt);

  /// The four state words as text ("w0 w1 w2 w3", decimal) and back.
  std::string state() const;
  /// Restores a state written by state(); returns false for malformed text.
  bool set_state(const std::string& text);

  bool operator==(const Random&) const = default;

 private:
  std::array<std::uint64_t, 4> s_{};
  double corner_ = 0.0;
};

}  // namespace flyer
