// The linear model against the thesis's LINMOD results, creep_factor 0.70:
// Table 6 (damping ratio within 0.002, natural frequency within 1%) and Table 8's LINMOD column
// (linear critical speed within 1 ft/s).
#include <gtest/gtest.h>

#include <cmath>

#include "rrw/modal_analysis.hpp"
#include "rrw/thesis_tables.hpp"

using namespace rrw;

namespace {
// The thesis setup, checked to be the creep factor the LINMOD tables were computed with.
Parameters setup(double yaw_lbft, double warp_lbft) {
  const Parameters p = thesis::setupParameters(yaw_lbft, warp_lbft);
  EXPECT_DOUBLE_EQ(p.creep_factor, 0.70);
  return p;
}
}  // namespace

class Table6 : public ::testing::TestWithParam<thesis::DampingRow> {};

TEST_P(Table6, HuntingModeMatchesLinmod) {
  const auto row = GetParam();
  const ModalAnalysis m = analyseModes(setup(row.yaw_stiffness_lbft, row.warp_stiffness_lbft),
                                       row.speed_ft_s * kMetresPerFoot);
  ASSERT_GE(m.hunting_mode, 0);
  const Mode& h = m.modes[static_cast<std::size_t>(m.hunting_mode)];
  EXPECT_NEAR(h.damping_ratio, row.damping_ratio, thesis::kTable6DampingRatioTolerance);
  EXPECT_NEAR(h.natural_frequency / row.natural_frequency_rad_s, 1.0,
              thesis::kTable6FrequencyTolerance)
      << h.natural_frequency << " rad/s";
}

INSTANTIATE_TEST_SUITE_P(AllRows, Table6,
                         ::testing::ValuesIn(thesis::table6Linmod().begin(),
                                             thesis::table6Linmod().end()));

class Table8Linmod : public ::testing::TestWithParam<thesis::HuntingRow> {};

TEST_P(Table8Linmod, CriticalSpeedWithinOneFootPerSecond) {
  const auto row = GetParam();
  const CriticalSpeed c =
      linearCriticalSpeed(setup(row.yaw_stiffness_lbft, row.warp_stiffness_lbft),
                          1.0 * kMetresPerFoot, 100.0 * kMetresPerFoot);
  ASSERT_TRUE(c.speed.has_value());
  EXPECT_NEAR(*c.speed / kMetresPerFoot, row.linmod_ft_s, thesis::kTable8LinmodTolerance_ft_s);
}

INSTANTIATE_TEST_SUITE_P(SevenSetups, Table8Linmod,
                         ::testing::ValuesIn(thesis::table8Hunting().begin(),
                                             thesis::table8Hunting().end()));

TEST(ThesisTables, TranscriptionIsComplete) {
  EXPECT_EQ(thesis::table2Experiment().size(), 22u);
  EXPECT_EQ(thesis::table6Linmod().size(), 23u);
  EXPECT_EQ(thesis::table8Hunting().size(), 7u);
}
