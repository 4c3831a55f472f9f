// Reproducible Gaussian noise for synthetic recordings and tests. std::normal_distribution's
// algorithm is left to each standard library, so a committed synthetic file would not be
// regenerated bit-for-bit elsewhere; std::mt19937_64 is fully specified by the standard, and the
// Box-Muller transform (Box & Muller 1958) on top of it is ours.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace rrw {

class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed) : engine_(seed) {}

  // A standard normal deviate.
  double operator()() {
    if (haveSpare_) {
      haveSpare_ = false;
      return spare_;
    }
    const double u1 = uniform(), u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log1p(-u1));  // 1 - u1 is in (0, 1]
    spare_ = r * std::sin(2.0 * std::numbers::pi * u2);
    haveSpare_ = true;
    return r * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  double uniform() {  // [0, 1) with 53 random bits
    return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool haveSpare_ = false;
};

}  // namespace rrw
