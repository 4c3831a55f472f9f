// The tabulated Hertz/Kalker creep coefficients (the default source) against the exact per-wheel
// computation they replace: off-grid contacts across the whole contact table, other loads, the
// Table 5 centred values, mirror symmetry, the exact source's errors, and whole runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "rrw/contact_table_geometry.hpp"
#include "rrw/contact_tabulated_creep.hpp"
#include "rrw/hunting_analysis.hpp"
#include "rrw/nonlinear_setup.hpp"
#include "rrw/presets.hpp"
#include "rrw/thesis_tables.hpp"
#include "rrw/units.hpp"

using namespace rrw;

namespace {

Parameters thesisTruck() { return thesisParameterSet().values; }

// Largest relative difference of the four coefficients.
double relativeError(const CreepCoefficients& a, const CreepCoefficients& e) {
  const auto rel = [](double x, double y) { return std::abs(x - y) / std::abs(y); };
  return std::max({rel(a.f11, e.f11), rel(a.f12, e.f12), rel(a.f22, e.f22), rel(a.f33, e.f33)});
}

// The measured worst case of the default grid (4096 cells) on the thesis table: 3.8e-6 (in the
// cells holding a kink of FAST1's linear Hertz and Kalker tables; 2e-9 on the tread).
constexpr double kTolerance = 5e-6;

}  // namespace

TEST(TabulatedCreep, MatchesTheExactSourceAcrossTheContactTable) {
  // Lateral positions off the table's grid (an irrational step) over its whole range, flange
  // jumps included, both wheels; and the contacts' rolling curvatures between the tabulated nodes.
  const Parameters p = thesisTruck();
  const TableGeometry g(bundledContactTable(), p);
  const auto tab = makeTabulatedCreep(p, g);
  const HertzKalkerCreep& exact = tab->exact();
  const double N = p.load_per_wheel;
  const int n = 20011;
  double worst = 0, worst_tread = 0;
  for (int i = 0; i < n; ++i) {
    const double y = g.maxLateral() * (-1.0 + 2.0 * (i + 1.0 / std::numbers::sqrt2) / (n + 1));
    const GeometrySample s = g.at(y);
    ASSERT_EQ(s.status, GeometryStatus::Ok);
    for (const WheelContact& w : {s.contact.left, s.contact.right}) {
      const double e = relativeError(tab->at(w, N), exact.at(w, N));
      worst = std::max(worst, e);
      if (w.contact_angle < g.flangeContactAngle()) worst_tread = std::max(worst_tread, e);
    }
  }
  std::printf(
      "  tabulated vs exact, %d off-grid positions x 2 wheels: max relative error %.2e "
      "(tread %.2e); %zu cells over %.3f..%.3f 1/m\n",
      n, worst, worst_tread, tab->cells(), tab->rollingCurvatureMin(), tab->rollingCurvatureMax());
  EXPECT_LT(worst, kTolerance);
  EXPECT_GT(worst, 0.0);  // it is an interpolation: not the exact source in disguise
  // Every curvature of the range, midway between nodes and at random offsets (where linear
  // interpolation is worst).
  double worst_k = 0;
  const double k0 = tab->rollingCurvatureMin(), k1 = tab->rollingCurvatureMax();
  for (int i = 0; i < 50000; ++i) {
    const double k = k0 + (k1 - k0) * std::fmod((i + 0.5) * 0.6180339887498949, 1.0);
    const WheelContact w{p.wheel_radius, 1.0 / (k - std::cos(0.05) / p.wheel_radius), 0.05};
    if (!(w.roller_radius > 0)) continue;
    worst_k = std::max(worst_k, relativeError(tab->at(w, N), exact.at(w, N)));
  }
  std::printf("  over the whole tabulated curvature range: max relative error %.2e\n", worst_k);
  EXPECT_LT(worst_k, kTolerance);
}

TEST(TabulatedCreep, OtherLoadsScaleAsHertzSays) {
  // a, b ~ N^(1/3): the table at the set's load serves any load, to the same tolerance.
  const Parameters p = thesisTruck();
  const TableGeometry g(bundledContactTable(), p);
  const auto tab = makeTabulatedCreep(p, g);
  for (double factor : {0.1, 0.5, 0.97, 2.0, 8.0}) {
    const double N = factor * p.load_per_wheel;
    for (double y : {0.0, 0.3 * g.maxLateral(), -0.77 * g.maxLateral(), 0.999 * g.maxLateral()}) {
      const WheelContact w = g.at(y).contact.left;
      EXPECT_LT(relativeError(tab->at(w, N), tab->exact().at(w, N)), kTolerance)
          << factor << " " << y;
    }
  }
}

TEST(TabulatedCreep, DefaultSetupKeepsTable5AtTheCentredPosition) {
  // The default setup's source is the tabulated one, and at the centre it still gives Table 5's
  // 100% values (f11 8656.3 lb, f12 4.1406 lb ft, f22 0.0033763 lb ft^2, f33 9547.5 lb) within 1%.
  const Parameters p = thesisTruck();
  const NonlinearSetup s = makeNonlinearSetup(p, {});
  ASSERT_NE(dynamic_cast<const TabulatedHertzKalkerCreep*>(s.creep.get()), nullptr);
  const WheelContact c = s.geometry->at(0.0).contact.left;
  const CreepCoefficients f = s.creep->at(c, p.load_per_wheel);
  const double lb = kNewtonsPerPound, ft = kMetresPerFoot;
  EXPECT_NEAR(f.f11 / lb / 8656.3, 1.0, 0.01);
  EXPECT_NEAR(f.f12 / (lb * ft) / 4.1406, 1.0, 0.01);
  EXPECT_NEAR(f.f22 / (lb * ft * ft) / 0.0033763, 1.0, 0.01);
  EXPECT_NEAR(f.f33 / lb / 9547.5, 1.0, 0.01);
  // The exact source stays reachable.
  const NonlinearSetup e = makeNonlinearSetup(
      p, {}, {.kind = GeometryKind::ContactTable, .creep = CreepKind::HertzKalkerExact});
  ASSERT_NE(dynamic_cast<const HertzKalkerCreep*>(e.creep.get()), nullptr);
  EXPECT_LT(relativeError(f, e.creep->at(c, p.load_per_wheel)), kTolerance);
}

TEST(TabulatedCreep, LeftAndRightAreMirrorImages) {
  // The symmetrised table makes the left wheel at y the right wheel at -y; the tabulated
  // coefficients depend on the contact alone, so they keep that symmetry (to the geometry's
  // round-off: its Hermite cubic evaluates the mirrored segment from the other end).
  const Parameters p = thesisTruck();
  const TableGeometry g(bundledContactTable(), p);
  const auto tab = makeTabulatedCreep(p, g);
  const double N = p.load_per_wheel;
  for (int i = 0; i <= 400; ++i) {
    const double y = g.maxLateral() * (i / 400.0) * 0.99991;
    const CreepCoefficients l = tab->at(g.at(y).contact.left, N);
    const CreepCoefficients r = tab->at(g.at(-y).contact.right, N);
    EXPECT_LT(relativeError(l, r), 1e-10) << y;
  }
}

TEST(TabulatedCreep, OutsideItsRangeAndBadInputItIsTheExactSource) {
  const Parameters p = thesisTruck();
  const TabulatedHertzKalkerCreep tab(p, 15.0, 20.0, 64);
  const double N = p.load_per_wheel;
  // Rolling curvature cos(0)/0.5 + 1/1 = 3 1/m: below the range, exact (bit for bit).
  const WheelContact far{0.5, 1.0, 0.0};
  const CreepCoefficients a = tab.at(far, N), b = tab.exact().at(far, N);
  EXPECT_EQ(a.f11, b.f11);
  EXPECT_EQ(a.f22, b.f22);
  // A node of the table is the exact value there.
  const WheelContact node{1.0, 1.0 / (15.0 + 5.0 * 17.0 / 64.0 - 1.0), 0.0};
  EXPECT_LT(relativeError(tab.at(node, N), tab.exact().at(node, N)), 1e-13);
  // The exact source's contract: lifted wheels get zeros, a NaN or infinite load throws, and so
  // does a radius <= 0.
  const WheelContact tread{p.wheel_radius, p.roller_radius, 0.05};
  EXPECT_EQ(tab.at(tread, 0.0).f11, 0.0);
  EXPECT_EQ(tab.at(tread, -1.0).f33, 0.0);
  EXPECT_THROW(tab.at(tread, std::numeric_limits<double>::quiet_NaN()), std::domain_error);
  EXPECT_THROW(tab.at(tread, std::numeric_limits<double>::infinity()), std::domain_error);
  EXPECT_THROW(tab.at({-0.1, p.roller_radius, 0.05}, N), std::domain_error);
  // A range the exact coefficients do not cover, or an empty one, is refused when built.
  EXPECT_THROW(TabulatedHertzKalkerCreep(p, 20.0, 10.0), InputError);
  EXPECT_THROW(TabulatedHertzKalkerCreep(p, 1e-6, 1e9, 16), InputError);
}

TEST(TabulatedCreep, RunsMatchTheExactSource) {
  // The thesis run (19.85 ft/s, x0 = -0.011 ft, saturation and bearing friction on, 10 s),
  // tabulated against exact: the lateral displacement agrees to 1e-5 of its amplitude (measured:
  // 2e-7, the size of the adaptive integrator's own error at rtol 1e-7, docs/performance.md).
  const Parameters p = thesisTruck();
  const NonlinearSetup tab = makeNonlinearSetup(p, {});
  const NonlinearSetup exact = makeNonlinearSetup(
      p, {}, {.kind = GeometryKind::ContactTable, .creep = CreepKind::HertzKalkerExact});
  NonlinearRunSettings s;
  s.speed = 19.85 * kMetresPerFoot;
  s.duration = 10;
  s.initial = thesisInitialState();
  const auto lateral = [&](const NonlinearModel& m) {
    std::vector<double> x;
    runNonlinear(m, s, SampleSink([&](const Sample& q) {
                   x.push_back(q.q[kX]);
                   return true;
                 }));
    return x;
  };
  const std::vector<double> xt = lateral(*tab.model), xe = lateral(*exact.model);
  ASSERT_EQ(xt.size(), xe.size());
  double diff = 0, scale = 0;
  for (std::size_t i = 0; i < xt.size(); ++i) {
    diff = std::max(diff, std::abs(xt[i] - xe[i]));
    scale = std::max(scale, std::abs(xe[i]));
  }
  std::printf("  thesis run, 10 s: max |x_tab - x_exact| / max |x| = %.2e\n", diff / scale);
  EXPECT_LT(diff / scale, 1e-5);
}

TEST(TabulatedCreep, HuntingClassesAtTable8SpeedsMatchTheExactSource) {
  // Two Table 8 setups (the softest and the stiffest), each at its flange-contact hunting speed
  // of the corrected model (20 and 45 ft/s, docs/nonlinear-model.md) and 1 ft/s below: the same
  // class, the same flange contact or not, and the same amplitude within 1% with either source.
  // (tests/core/test_table8_nonlinear.cpp checks all seven speeds on the tabulated default.)
  struct Row {
    double yaw_lbft, warp_lbft, speed_ft_s;
  };
  for (const Row& row : {Row{0.0, 227.6, 20.0}, Row{350.0, 682.8, 45.0}}) {
    const Parameters p = thesis::setupParameters(row.yaw_lbft, row.warp_lbft);
    const NonlinearSetup tab = makeNonlinearSetup(p, {});
    const NonlinearSetup exact = makeNonlinearSetup(
        p, {}, {.kind = GeometryKind::ContactTable, .creep = CreepKind::HertzKalkerExact});
    const HuntingSettings s;
    bool hunts_at_speed = false;
    for (double v : {row.speed_ft_s - 1.0, row.speed_ft_s}) {
      const HuntingRun a = classifyHunting(*tab.model, v * kMetresPerFoot, s);
      const HuntingRun b = classifyHunting(*exact.model, v * kMetresPerFoot, s);
      EXPECT_EQ(a.cls, b.cls) << row.yaw_lbft << "/" << row.warp_lbft << " at " << v;
      EXPECT_EQ(a.last_flange_contact.has_value(), b.last_flange_contact.has_value()) << v;
      EXPECT_NEAR(a.last_window_amplitude, b.last_window_amplitude,
                  0.01 * b.last_window_amplitude + 1e-9)
          << v;
      if (v == row.speed_ft_s) hunts_at_speed = a.cls == HuntingClass::FlangeContactHunting;
    }
    EXPECT_TRUE(hunts_at_speed) << row.yaw_lbft << "/" << row.warp_lbft;
  }
}
