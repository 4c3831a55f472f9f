// The decaying-sinusoid fit against exact damped sinusoids.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rrw/decay_fit.hpp"

using namespace rrw;

TEST(DecayFit, RecoversAnExactDampedSinusoidWithOffset) {
  const double zeta = 0.077, wn = 11.38, wd = wn * std::sqrt(1 - zeta * zeta);
  std::vector<double> t, x;
  for (int i = 0; i <= 8000; ++i) {
    const double s = i * 1e-3;
    t.push_back(s);
    x.push_back(0.003 * std::exp(-zeta * wn * s) * std::cos(wd * s + 0.4) + 1e-4);
  }
  const DecayFit f = fitDecayingSinusoid(t, x);
  ASSERT_TRUE(f.ok) << f.problem;
  EXPECT_NEAR(f.damping_ratio, zeta, 1e-8);
  EXPECT_NEAR(f.natural_frequency, wn, 1e-7);
  EXPECT_NEAR(f.offset, 1e-4, 1e-10);
  EXPECT_LT(f.rms_residual, 1e-12);
}

TEST(DecayFit, GrowingOscillationGivesNegativeDamping) {
  std::vector<double> t, x;
  for (int i = 0; i <= 4000; ++i) {
    t.push_back(i * 1e-3);
    x.push_back(1e-3 * std::exp(0.2 * t.back()) * std::sin(20 * t.back()));
  }
  const DecayFit f = fitDecayingSinusoid(t, x);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.decay_rate, -0.2, 1e-8);
  EXPECT_LT(f.damping_ratio, 0);
}

TEST(DecayFit, TooFewExtremaIsAnAnswerNotACrash) {
  std::vector<double> t{0, 1, 2, 3}, x{0, 1, 2, 3};
  EXPECT_FALSE(fitDecayingSinusoid(t, x).ok);
  EXPECT_FALSE(fitDecayingSinusoid({}, {}).ok);
}
