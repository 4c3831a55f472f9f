// fast_trig's inlined sine and cosine against libm: within one ulp over the angles the nonlinear
// model meets (contact angles to 1.15 rad, both reduction branches), libm beyond, NaN kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "rrw/fast_trig.hpp"

namespace {

// Units in the last place between a and b (0 when equal), counted up to 4.
int ulpsApart(double a, double b) {
  int n = 0;
  for (double x = b; x != a && n < 4; ++n) x = std::nextafter(x, a);
  return n;
}

}  // namespace

TEST(FastTrig, WithinAnUlpOfLibmOnTheModelsAngles) {
  int worst = 0, differing = 0, samples = 0;
  // Odd step so the grid does not sit on round numbers; both branches (|x| <= pi/4, <= 1.5).
  for (double x = -1.6; x <= 1.6; x += 1.0 / 4099.0, ++samples) {
    const auto sc = rrw::fast_trig::sinCos(x);
    const int s = ulpsApart(sc.sin, std::sin(x)), c = ulpsApart(sc.cos, std::cos(x));
    const int s1 = ulpsApart(rrw::fast_trig::sin(x), std::sin(x));
    worst = std::max({worst, s, c, s1});
    differing += (s != 0 || c != 0);
  }
  EXPECT_LE(worst, 1);
  EXPECT_LT(differing, samples / 10);  // mostly the same double
  // Small angles (roll, yaw): relative accuracy, not just absolute.
  for (double x = 1e-12; x < 0.1; x *= 1.37) {
    EXPECT_LE(ulpsApart(rrw::fast_trig::sin(x), std::sin(x)), 1) << x;
    EXPECT_LE(ulpsApart(rrw::fast_trig::sinCos(-x).sin, std::sin(-x)), 1) << x;
    EXPECT_LE(ulpsApart(rrw::fast_trig::sinCos(x).cos, std::cos(x)), 1) << x;
  }
  EXPECT_EQ(rrw::fast_trig::sinCos(0.0).sin, 0.0);
  EXPECT_EQ(rrw::fast_trig::sinCos(0.0).cos, 1.0);
}

TEST(FastTrig, OutsideItsRangeItIsLibm) {
  for (double x : {1.5000001, -2.0, 3.0, 100.0, -1e6}) {
    EXPECT_EQ(rrw::fast_trig::sinCos(x).sin, std::sin(x)) << x;
    EXPECT_EQ(rrw::fast_trig::sinCos(x).cos, std::cos(x)) << x;
    EXPECT_EQ(rrw::fast_trig::sin(x), std::sin(x)) << x;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(rrw::fast_trig::sinCos(nan).sin));
  EXPECT_TRUE(std::isnan(rrw::fast_trig::sinCos(nan).cos));
  EXPECT_TRUE(std::isnan(rrw::fast_trig::sin(nan)));
}
