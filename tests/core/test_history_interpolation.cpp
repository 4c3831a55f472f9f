#include <gtest/gtest.h>

#include "rrw/history_interpolation.hpp"

namespace {

rrw::Sample sample(double t, double x) {
  rrw::Sample s;
  s.t = t;
  s.q[rrw::kX] = x;
  s.q[rrw::kWarp] = -2 * x;
  return s;
}

TEST(HistoryInterpolation, InterpolatesBetweenSamplesAndClampsAtTheEnds) {
  const rrw::TimeHistory h = {sample(0.0, 1.0), sample(0.1, 3.0), sample(0.3, -1.0)};
  EXPECT_NEAR(rrw::stateAt(h, 0.05)[rrw::kX], 2.0, 1e-12);
  EXPECT_NEAR(rrw::stateAt(h, 0.2)[rrw::kX], 1.0, 1e-12);
  EXPECT_NEAR(rrw::stateAt(h, 0.2)[rrw::kWarp], -2.0, 1e-12);
  EXPECT_DOUBLE_EQ(rrw::stateAt(h, 0.1)[rrw::kX], 3.0);
  EXPECT_DOUBLE_EQ(rrw::stateAt(h, -1.0)[rrw::kX], 1.0);
  EXPECT_DOUBLE_EQ(rrw::stateAt(h, 9.0)[rrw::kX], -1.0);
  EXPECT_DOUBLE_EQ(rrw::startTime(h), 0.0);
  EXPECT_DOUBLE_EQ(rrw::endTime(h), 0.3);
}

TEST(HistoryInterpolation, EmptyAndSingleSampleHistories) {
  EXPECT_TRUE(rrw::stateAt({}, 1.0).isZero());
  EXPECT_DOUBLE_EQ(rrw::endTime({}), 0.0);
  const rrw::TimeHistory one = {sample(0.5, 4.0)};
  EXPECT_DOUBLE_EQ(rrw::stateAt(one, 0.0)[rrw::kX], 4.0);
  EXPECT_DOUBLE_EQ(rrw::stateAt(one, 1.0)[rrw::kX], 4.0);
}

}  // namespace
