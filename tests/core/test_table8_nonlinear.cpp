// The nonlinear model against Table 8's NLINMOD column (thesis 5.4) and the frequency rise at
// flange contact (Chapter 5), on the default configuration: the Appendix C contact table with
// Hertz/Kalker coefficients per wheel, the thesis's x0 = -0.011 ft, 20 s runs, 1 ft/s steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rrw/hunting_analysis.hpp"
#include "rrw/modal_analysis.hpp"
#include "rrw/nonlinear_setup.hpp"
#include "rrw/presets.hpp"
#include "rrw/thesis_tables.hpp"
#include "rrw/units.hpp"

using namespace rrw;

namespace {
const double kFt = kMetresPerFoot;
}  // namespace

TEST(Table8Nonlinear, DefaultsAreNlinmodsGeometryAndCreep) {
  // NLINMOD: LOOKUP into the Appendix C table, CREEP recomputing FAST1's coefficients per wheel.
  const GeometryChoice g{};
  EXPECT_EQ(g.kind, GeometryKind::ContactTable);
  EXPECT_EQ(g.creep, CreepKind::HertzKalker);
}

// One test per Table 8 row (ctest runs them side by side).
class Table8Row : public ::testing::TestWithParam<std::size_t> {};

// Where a row's scan starts: 5 ft/s below its linear critical speed, on the whole ft/s, never
// below the 10 ft/s the scans used to start from. The full scans from 10 ft/s
// (docs/nonlinear-model.md, `rollerrig-cli validate`) put every row's first flange-contact
// hunting 0.4-2.2 ft/s below its linear critical speed (the subcritical branch), so 5 leaves at
// least 2.8 ft/s in hand. The speeds below the start, with no flange contact, were 136 of the
// seven scans' 174 runs. The test checks that the start is below the hunting speed.
double scanStartFtS(const Parameters& p) {
  const CriticalSpeed c = linearCriticalSpeed(p, 1 * kFt, 100 * kFt);
  if (!c.speed) return 10;
  return std::max(10.0, std::floor(*c.speed / kFt) - 5);
}

TEST_P(Table8Row, FlangeContactHuntingSpeedAgainstNlinmod) {
  // Tolerance 3 ft/s, rollerrig-cli validate's for the corrected model, and what it can defend: the
  // thesis stepped the speed by whole ft/s (a reading is +-1 ft/s of quantisation on each side),
  // and the corrected model sits systematically lower than NLINMOD (by 1-3 ft/s, mean 1.9; see
  // docs/nonlinear-model.md for the investigation): its large-amplitude cycle from x0 = -0.011
  // ft, which starts 0.02 in full size from the flange, exists a little below the linear
  // critical speed where NLINMOD's sat a little above it. The search scans from scanStartFtS up
  // to 4 past the thesis value; the first flange-contact speed must fall inside, or the test
  // fails.
  const thesis::HuntingRow& row = thesis::table8Hunting()[GetParam()];
  HuntingSettings s;  // x0 = -0.011 ft, 20 s, the adaptive integrator
  s.stop_at_flange_contact_speed = true;
  const Parameters p = thesis::setupParameters(row.yaw_stiffness_lbft, row.warp_stiffness_lbft);
  const auto setup = makeNonlinearSetup(p, {});
  const double from = scanStartFtS(p);
  const HuntingSearch h =
      huntingSpeedSearch(*setup.model, from * kFt, (row.nlinmod_ft_s + 4) * kFt, 1 * kFt, s);
  ASSERT_TRUE(h.flange_contact_speed.has_value())
      << row.yaw_stiffness_lbft << "/" << row.warp_stiffness_lbft;
  // The scan starts below the hunting speed: no flange contact at its first speed. A start at
  // or above the hunting speed would report the start itself, so it fails here instead.
  ASSERT_FALSE(h.runs.empty());
  EXPECT_FALSE(hasFlangeContact(h.runs.front().cls))
      << "scan started at " << from << " ft/s, already " << huntingClassName(h.runs.front().cls);
  EXPECT_GT(*h.flange_contact_speed / kFt, from);
  const double v = *h.flange_contact_speed / kFt;
  std::printf(
      "  K_theta %6.1f K_w %6.1f: flange-contact hunting %4.0f ft/s, NLINMOD %4.0f (scan from "
      "%.0f)\n",
      row.yaw_stiffness_lbft, row.warp_stiffness_lbft, v, row.nlinmod_ft_s, from);
  EXPECT_LE(std::abs(v - row.nlinmod_ft_s), thesis::kTable8NlinmodTolerance_ft_s + 1e-9)
      << row.yaw_stiffness_lbft << "/" << row.warp_stiffness_lbft << ": " << v;
  // The bias the docs explain, row by row (the seven rows' mean used to be checked to lie in
  // (-3, 0); every row at or below NLINMOD and within 3 of it implies that): never above.
  EXPECT_LE(v, row.nlinmod_ft_s + 1e-9);
  // Hunting is sustained: the onset of sustained oscillation is at or below it.
  ASSERT_TRUE(h.onset_speed.has_value());
  EXPECT_LE(*h.onset_speed, *h.flange_contact_speed + 1e-9);

  // The hunting-speed table's shortcuts (`validate`, the benchmark): the scan tolerance and no
  // decay fits must give this row's scan unchanged, the class of every speed and so both speeds.
  HuntingSettings table = s;
  table.rtol = kHuntingScanRtol;
  table.fit_decay = false;
  const HuntingSearch t =
      huntingSpeedSearch(*setup.model, from * kFt, (row.nlinmod_ft_s + 4) * kFt, 1 * kFt, table);
  EXPECT_EQ(t.flange_contact_speed, h.flange_contact_speed);
  EXPECT_EQ(t.onset_speed, h.onset_speed);
  ASSERT_EQ(t.runs.size(), h.runs.size());
  for (std::size_t i = 0; i < h.runs.size(); ++i)
    EXPECT_EQ(huntingClassName(t.runs[i].cls), huntingClassName(h.runs[i].cls))
        << h.runs[i].speed / kFt << " ft/s";
}

TEST(Table8Nonlinear, HasSevenRows) { EXPECT_EQ(thesis::table8Hunting().size(), 7u); }

INSTANTIATE_TEST_SUITE_P(Table8Nonlinear, Table8Row, ::testing::Range<std::size_t>(0, 7));

TEST(Table8Nonlinear, AFirstSwingThatTouchesTheFlangeIsNotHunting) {
  // x0 = -0.011 ft starts within 0.02 in (full size) of the flange: below the hunting speed the
  // first swings reach it and the truck then settles, which the thesis did not call hunting.
  // K_theta 0, K_w 455.2 at 27 ft/s: flange contact in the transient, none in the last window.
  const auto setup = makeNonlinearSetup(thesis::setupParameters(0.0, 455.2), {});
  HuntingSettings s;
  const HuntingRun r = classifyHunting(*setup.model, 27 * kFt, s);
  ASSERT_TRUE(r.first_flange_contact.has_value());
  ASSERT_TRUE(r.last_flange_contact.has_value());
  EXPECT_LT(*r.last_flange_contact, r.end_time - s.window);
  EXPECT_FALSE(hasFlangeContact(r.cls)) << huntingClassName(r.cls);
}

TEST(Table8Nonlinear, FrequencyRisesAtTheOnsetOfFlangeContact) {
  // Chapter 5: "the nonlinear model simulates the experimentally observed increase in oscillation
  // frequency that accompanies the onset of flange contact". Thesis truck (K_theta 350, K_w
  // 455.2): the flange-free cycle just below the flange-contact speed against the flange-contact
  // cycle at it and above. Past the onset the frequency also exceeds the linear natural
  // frequency at the same speed (the flange's steep contact angles stiffen the truck).
  const Parameters p = thesisParameterSet().values;
  const auto setup = makeNonlinearSetup(p, {});
  const HuntingSearch h = huntingSpeedSearch(*setup.model, 36 * kFt, 45 * kFt, 1 * kFt, {});
  ASSERT_TRUE(h.flange_contact_speed.has_value());
  const HuntingRun* below = nullptr;
  const HuntingRun* at = nullptr;
  for (const HuntingRun& r : h.runs) {
    if (r.speed < *h.flange_contact_speed && r.cls == HuntingClass::SmallAmplitudeLimitCycle)
      below = &r;
    if (!at && r.cls == HuntingClass::FlangeContactHunting) at = &r;
  }
  ASSERT_NE(below, nullptr) << "no flange-free cycle below the flange-contact speed";
  ASSERT_NE(at, nullptr);
  std::printf("  flange-free %.3f rad/s at %.0f ft/s; flange contact %.3f rad/s at %.0f ft/s\n",
              below->frequency, below->speed / kFt, at->frequency, at->speed / kFt);
  // A rise well beyond the speed's own share: the linear model's frequency grows in proportion
  // to speed (kinematic), so compare per unit speed.
  EXPECT_GT(at->frequency / at->speed, 1.02 * below->frequency / below->speed);
  const HuntingRun& last = h.runs.back();
  ASSERT_EQ(last.cls, HuntingClass::FlangeContactHunting);
  const ModalAnalysis m = analyseModes(p, last.speed);
  EXPECT_GT(last.frequency,
            1.05 * m.modes[static_cast<std::size_t>(m.hunting_mode)].natural_frequency);
}

TEST(Table8Nonlinear, StoppingAtTheHuntingSpeedFindsTheSameSpeeds) {
  // The table's shortcut (leave out the speeds above the first flange contact) must give the
  // full search's speeds and, below them, its runs.
  const auto setup = makeNonlinearSetup(thesisParameterSet().values, {});
  HuntingSettings s;
  s.duration = 10;
  const HuntingSearch full = huntingSpeedSearch(*setup.model, 34 * kFt, 46 * kFt, 2 * kFt, s);
  s.stop_at_flange_contact_speed = true;
  const HuntingSearch cut = huntingSpeedSearch(*setup.model, 34 * kFt, 46 * kFt, 2 * kFt, s);
  ASSERT_TRUE(full.flange_contact_speed.has_value());
  EXPECT_EQ(cut.flange_contact_speed, full.flange_contact_speed);
  EXPECT_EQ(cut.onset_speed, full.onset_speed);
  ASSERT_LT(cut.runs.size(), full.runs.size());
  EXPECT_EQ(cut.runs.back().speed, *full.flange_contact_speed);
  for (std::size_t i = 0; i < cut.runs.size(); ++i) {
    EXPECT_EQ(cut.runs[i].cls, full.runs[i].cls);
    EXPECT_EQ(cut.runs[i].amplitude, full.runs[i].amplitude);
  }
}

TEST(Table8Nonlinear, ListingModeReproducesFigure21AndItsTable8Row) {
  // Thesis 5.4, Figure 21: NLINMOD "simulates small amplitude hunting" at 40 ft/s with K_theta
  // 350 and K_w 455.2, and Table 8 puts that truck's hunting speed at 42 ft/s. The listing mode
  // (NLINMOD's printed choices, RK4 at h = 1e-4 s) must give both: a flange-free cycle at 40 and
  // the first sustained flange contact within 2 ft/s of 42 (here scanned from 40; the full scan
  // from 10 ft/s is in docs/nonlinear-model.md).
  const auto setup = makeNonlinearSetup(thesisParameterSet().values, {.listing_mode = true});
  HuntingSettings s;
  s.stop_at_flange_contact_speed = true;
  const HuntingSearch h = huntingSpeedSearch(*setup.model, 40 * kFt, 44 * kFt, 1 * kFt, s);
  ASSERT_FALSE(h.runs.empty());
  EXPECT_EQ(h.runs.front().cls, HuntingClass::SmallAmplitudeLimitCycle)
      << huntingClassName(h.runs.front().cls);
  EXPECT_GT(h.runs.front().amplitude, 1e-3 * kFt);  // hunting, not a residual ripple
  ASSERT_TRUE(h.flange_contact_speed.has_value());
  EXPECT_NEAR(*h.flange_contact_speed / kFt, 42.0,
              thesis::kTable8NlinmodListingTolerance_ft_s + 1e-9);
}
