// Hertz contact ellipse, Kalker's coefficients and the per-wheel creep coefficients against
// the thesis's Table 5, Hertz's closed forms and the printed CONST table.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "rrw/contact_mechanics.hpp"
#include "rrw/contact_table_geometry.hpp"
#include "rrw/presets.hpp"

using namespace rrw;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
Parameters thesis() { return thesisParameterSet().values; }

struct Imperial {
  double f11, f12, f22, f33;  // lbf, lbf ft, lbf ft^2, lbf
};
Imperial imperial(const CreepCoefficients& c) {
  const double lb = kNewtonsPerPound, ft = kMetresPerFoot;
  return {c.f11 / lb, c.f12 / (lb * ft), c.f22 / (lb * ft * ft), c.f33 / lb};
}

// The exact Hertz ellipse (Johnson, "Contact Mechanics", 1985, eq. 3.64): with e the
// eccentricity (b = a sqrt(1 - e^2), a the major semi-axis, along the smaller curvature A),
//   B/A = ((a/b)^2 E(e) - K(e)) / (K(e) - E(e)),   A = 3 P (K(e) - E(e)) / (2 pi E* e^2 a^3),
// 1/E* = 2 (1 - nu^2)/E for one material. Solved for e by bisection.
struct Exact {
  double major, minor;
};
Exact exactHertz(double A, double B, double load, double E, double nu) {
  const double ratio = B / A;
  double lo = 1e-9, hi = 1 - 1e-13;
  for (int i = 0; i < 200; ++i) {
    const double e = 0.5 * (lo + hi);
    const double K = std::comp_ellint_1(e), Ee = std::comp_ellint_2(e);
    const double r = (Ee / (1 - e * e) - K) / (K - Ee);
    (r < ratio ? lo : hi) = e;
  }
  const double e = 0.5 * (lo + hi);
  const double K = std::comp_ellint_1(e), Ee = std::comp_ellint_2(e);
  const double e_star = E / (2 * (1 - nu * nu));
  const double a = std::cbrt(3 * load * (K - Ee) / (2 * kPi * e_star * e * e * A));
  return {a, a * std::sqrt(1 - e * e)};
}

// Curvature sums with the given rolling and transverse values (1/m): a unit-radius wheel with no
// contact angle, a roller making up the rest of the rolling sum, a crown making the transverse.
PrincipalCurvatures curvatures(double rolling, double transverse) {
  const WheelContact c{1.0, 1.0 / (rolling - 1.0), 0.0};
  return wheelRollerCurvatures(c, 0.0, 1.0 / transverse);
}

}  // namespace

TEST(ContactMechanics, Table5CreepCoefficientsAtTheCentredPosition) {
  // The thesis truck centred: N = 25.9 lbf, R_o = 0.3 ft, R_r = 0.5417 ft, R_c = 0.167 ft, E =
  // 30e6 psi, nu = 0.25, the centred contact angle of the table (0.04995 rad).
  // Result: +0.02%, -0.09%, -0.64%, +0.54%. The residual is in Table 5 itself: f33/f11 = C11/C22
  // depends on a/b and nu only, and Table 5's 1.1030 needs a/b = 1.154 at nu = 0.25, while its
  // f12/f11 and f22/f11 (c C23/C22 and c^2 C33/C22) put a/b at 1.10; no single ellipse fits all
  // four better than 0.6% with the printed CONST table. The other inputs one might suspect do
  // not close the gap: R_r = 0.5413 ft (the listing's LOOKUP at the centre) gives f22 -0.64%,
  // f33 +0.53%; R_c = 1/6 ft (FAST1's RPINV = 6) -0.88%, +0.50%; delta = 0 -0.65%, +0.51%.
  const Parameters p = thesis();
  const TableGeometry g(bundledContactTable(), p);
  const WheelContact centred = g.at(0.0).contact.left;
  ASSERT_NEAR(centred.contact_angle, 0.04995, 1e-12);
  const HertzKalkerCreep creep(p);
  const Imperial f = imperial(creep.at(centred, p.load_per_wheel));
  std::printf(
      "Table 5 (100%%): f11 %.1f lbf (8656.3), f12 %.4f lbf ft (4.1406), "
      "f22 %.7f lbf ft^2 (0.0033763), f33 %.1f lbf (9547.5)\n",
      f.f11, f.f12, f.f22, f.f33);
  EXPECT_NEAR(f.f11 / 8656.3, 1.0, 0.01);
  EXPECT_NEAR(f.f12 / 4.1406, 1.0, 0.01);
  EXPECT_NEAR(f.f22 / 0.0033763, 1.0, 0.01);
  EXPECT_NEAR(f.f33 / 9547.5, 1.0, 0.01);
  // Table 5's own SI column for f11: 38503.2 N.
  EXPECT_NEAR(creep.at(centred, p.load_per_wheel).f11 / 38503.2, 1.0, 0.01);
  // The right wheel of the centred wheelset is the left one's mirror image.
  const Imperial r = imperial(creep.at(g.at(0.0).contact.right, p.load_per_wheel));
  EXPECT_NEAR(r.f11, f.f11, 1e-9);
  EXPECT_NEAR(r.f22, f.f22, 1e-15);
}

TEST(ContactMechanics, TheThesisContactIsNearlyCircularLongerAlongTheRollingDirection) {
  // Rolling sum cos(0.04995)/0.3 + 1/0.5417 = 5.178/ft against the crown's 1/0.167 = 5.988/ft:
  // theta = acos(0.810/11.166) = 85.82 deg, a/b = 1.102.
  const Parameters p = thesis();
  const WheelContact c{p.wheel_radius, p.roller_radius, 0.04995};
  const PrincipalCurvatures k = wheelRollerCurvatures(c, 0.0, p.rail_crown_radius);
  const double ft = kMetresPerFoot;
  EXPECT_NEAR(k.rolling * ft, std::cos(0.04995) / 0.3 + 1 / 0.5417, 1e-12);
  EXPECT_NEAR(k.transverse * ft, 1 / 0.167, 1e-12);
  const double theta = hertzAngle(hertzSums(k));
  EXPECT_NEAR(theta / kDeg, 85.82, 0.01);
  const ContactEllipse e = hertzEllipse(k, p.load_per_wheel, p.youngs_modulus, p.poisson_ratio);
  EXPECT_NEAR(e.a / e.b, 1.102, 0.001);
  // Against the exact ellipse: the table's linear interpolation at 85.8 deg is within 0.1%.
  const HertzSums s = hertzSums(k);
  const double A = s.a_plus_b - s.b_minus_a, B = s.a_plus_b + s.b_minus_a;  // 2A, 2B
  const Exact x = exactHertz(A / 2, B / 2, p.load_per_wheel, p.youngs_modulus, p.poisson_ratio);
  EXPECT_NEAR(e.a / x.major, 1.0, 1e-3);
  EXPECT_NEAR(e.b / x.minor, 1.0, 1e-3);
}

TEST(Hertz, EqualSpheresGiveTheClassicalCircle) {
  // Two steel spheres of radius 10 mm pressed by 100 N: a = (3 P R* / (4 E*))^(1/3) with
  // R* = R/2 and 1/E* = 2 (1 - nu^2)/E (Johnson, "Contact Mechanics", eq. 4.22).
  const double R = 0.01, P = 100, E = 210e9, nu = 0.3;
  const WheelContact c{R, R, 0.0};
  const PrincipalCurvatures k = wheelRollerCurvatures(c, 1.0 / R, R);
  EXPECT_NEAR(hertzAngle(hertzSums(k)), kPi / 2, 1e-15);
  const ContactEllipse e = hertzEllipse(k, P, E, nu);
  const double expected = std::cbrt(3 * P * (R / 2) / (4 * E / (2 * (1 - nu * nu))));
  EXPECT_NEAR(e.a / expected, 1.0, 1e-12);
  EXPECT_NEAR(e.b / expected, 1.0, 1e-12);
  EXPECT_NEAR(expected, 1.481e-4, 0.001e-4);  // about 0.15 mm
}

TEST(Hertz, EllipsesAtTableNodesMatchTheEllipticIntegralSolution) {
  // Timoshenko & Goodier's m, n are 3-4 digit values: the exact solution agrees to 0.15%.
  for (double deg : {10.0, 20.0, 30.0, 45.0, 60.0, 80.0}) {
    const double ratio = (1 + std::cos(deg * kDeg)) / (1 - std::cos(deg * kDeg));  // B/A
    const double A = 1.5;
    const PrincipalCurvatures k = curvatures(2 * A, 2 * A * ratio);
    EXPECT_NEAR(hertzAngle(hertzSums(k)) / kDeg, deg, 1e-9);
    const ContactEllipse e = hertzEllipse(k, 50.0, 200e9, 0.25);
    const Exact x = exactHertz(A, A * ratio, 50.0, 200e9, 0.25);
    EXPECT_NEAR(e.a / x.major, 1.0, 1.5e-3) << deg;  // rolling curvature smaller: a is major
    EXPECT_NEAR(e.b / x.minor, 1.0, 1.5e-3) << deg;
    // Swapping the curvatures turns the ellipse: the major axis follows the smaller curvature.
    const ContactEllipse t = hertzEllipse(curvatures(2 * A * ratio, 2 * A), 50.0, 200e9, 0.25);
    EXPECT_NEAR(t.b, e.a, 1e-15);
    EXPECT_NEAR(t.a, e.b, 1e-15);
  }
}

TEST(Hertz, CoefficientTableNodesAndLimits) {
  const HertzCoefficients at30 = hertzCoefficients(30 * kDeg);
  EXPECT_NEAR(at30.m, 2.731, 1e-12);
  EXPECT_NEAR(at30.n, 0.493, 1e-12);
  const HertzCoefficients at90 = hertzCoefficients(kPi / 2);
  EXPECT_NEAR(at90.m, 1.0, 1e-12);
  EXPECT_NEAR(at90.n, 1.0, 1e-12);
  // Halfway between 85 and 90 deg: linear (SLI).
  const HertzCoefficients mid = hertzCoefficients(87.5 * kDeg);
  EXPECT_NEAR(mid.m, (1.061 + 1.0) / 2, 1e-12);
  EXPECT_THROW(hertzCoefficients(0.1 * kDeg), std::domain_error);
  EXPECT_THROW(hertzCoefficients(std::numeric_limits<double>::quiet_NaN()), std::domain_error);
  // m falls and n rises monotonically with theta.
  double m = 1e9, n = 0;
  for (double deg = 0.5; deg <= 90; deg += 0.25) {
    const HertzCoefficients c = hertzCoefficients(deg * kDeg);
    EXPECT_LT(c.m, m + 1e-12);
    EXPECT_GT(c.n, n - 1e-12);
    m = c.m;
    n = c.n;
  }
}

TEST(Kalker, NodesReadOffTheConstTable) {
  // Kalker's table as printed in CONST: a/b = 1 (the circle), nu = 0.25.
  KalkerCoefficients c = kalkerCoefficients(1.0, 0.25);
  EXPECT_NEAR(c.c11, 4.12, 1e-12);
  EXPECT_NEAR(c.c22, 3.67, 1e-12);
  EXPECT_NEAR(c.c23, 1.47, 1e-12);
  EXPECT_NEAR(c.c33, 1.19, 1e-12);
  // a/b = 0.5, nu = 0; a/b = 2 (Kalker's row b/a = 0.5), nu = 0.5; a/b = 10, nu = 0.25.
  c = kalkerCoefficients(0.5, 0.0);
  EXPECT_NEAR(c.c11, 2.88, 1e-12);
  EXPECT_NEAR(c.c23, 0.827, 1e-12);
  EXPECT_NEAR(c.c33, 1.74, 1e-12);
  c = kalkerCoefficients(2.0, 0.5);
  EXPECT_NEAR(c.c11, 6.11, 1e-12);
  EXPECT_NEAR(c.c22, 5.56, 1e-12);
  EXPECT_NEAR(c.c23, 2.96, 1e-12);
  EXPECT_NEAR(c.c33, 0.650, 1e-12);
  c = kalkerCoefficients(10.0, 0.25);
  EXPECT_NEAR(c.c22, 12.8, 1e-12);
  // Between nodes: linear in a/b (a/b = 0.15 halfway between 0.1 and 0.2 at nu = 0).
  EXPECT_NEAR(kalkerCoefficients(0.15, 0.0).c33, (6.42 + 3.46) / 2, 1e-12);
  // Between the nu nodes: the quadratic through nu = 0, 0.25, 0.5 at a/b = 1, C11 3.40, 4.12,
  // 5.20: at nu = 0.3, 3.40 + 2(-5.20 + 4 4.12 - 3 3.40)(0.3) + 8(5.20 - 2 4.12 + 3.40)(0.09).
  EXPECT_NEAR(kalkerCoefficients(1.0, 0.3).c11,
              3.40 + 2 * (-5.20 + 4 * 4.12 - 3 * 3.40) * 0.3 + 8 * (5.20 - 2 * 4.12 + 3.40) * 0.09,
              1e-12);
}

TEST(Kalker, AsymptoticFormulasJoinTheTableAtEleven) {
  // CONST's a/b = 11 column is the expansions at 11 to its printed 3-4 digits (0.208 for
  // 0.20755 is the worst, 0.22%).
  for (double nu : {0.0, 0.25, 0.5}) {
    const KalkerCoefficients t = kalkerCoefficients(11.0, nu);
    const KalkerCoefficients a = kalkerCoefficients(11.0 * (1 + 1e-12), nu);
    EXPECT_NEAR(a.c11 / t.c11, 1.0, 2.5e-3) << nu;
    EXPECT_NEAR(a.c22 / t.c22, 1.0, 2.5e-3) << nu;
    EXPECT_NEAR(a.c23 / t.c23, 1.0, 2.5e-3) << nu;
    EXPECT_NEAR(a.c33 / t.c33, 1.0, 2.5e-3) << nu;
  }
  // At nu = 0 the expansion's C33 is pi/4 for any slender ellipse.
  EXPECT_NEAR(kalkerCoefficients(50.0, 0.0).c33, kPi / 4, 1e-12);
}

TEST(Kalker, SymmetryMonotonicityAndDomain) {
  double prev11 = 0, prev22 = 0, prev23 = 0, prev33 = 1e9;
  for (double r = 0.1; r <= 40.0; r *= 1.01) {
    // Kalker: with nu = 0 longitudinal and lateral creep are the same problem.
    const KalkerCoefficients z = kalkerCoefficients(r, 0.0);
    EXPECT_NEAR(z.c11, z.c22, 1e-12) << r;
    const KalkerCoefficients c = kalkerCoefficients(r, 0.25);
    EXPECT_GE(c.c11, prev11 - 1e-12) << r;
    EXPECT_GE(c.c22, prev22 - 1e-12) << r;
    EXPECT_GE(c.c23, prev23 - 1e-12) << r;
    EXPECT_LE(c.c33, prev33 + 1e-12) << r;
    prev11 = c.c11;
    prev22 = c.c22;
    prev23 = c.c23;
    prev33 = c.c33;
  }
  EXPECT_THROW(kalkerCoefficients(0.09, 0.25), std::domain_error);
  EXPECT_THROW(kalkerCoefficients(std::numeric_limits<double>::quiet_NaN(), 0.25),
               std::domain_error);
  EXPECT_THROW(kalkerCoefficients(std::numeric_limits<double>::infinity(), 0.25),
               std::domain_error);
  EXPECT_THROW(kalkerCoefficients(1.0, 0.6), std::domain_error);
}

TEST(CreepCoefficients, PowersOfTheEllipseSizeAndLoad) {
  const KalkerCoefficients k{4.0, 3.0, 1.5, 1.2};
  const CreepCoefficients f = creepCoefficients({4.0, 1.0}, 10.0, k);  // c = 2
  EXPECT_DOUBLE_EQ(f.f11, 10.0 * 4 * 3.0);
  EXPECT_DOUBLE_EQ(f.f12, 10.0 * 8 * 1.5);
  EXPECT_DOUBLE_EQ(f.f22, 10.0 * 16 * 1.2);
  EXPECT_DOUBLE_EQ(f.f33, 10.0 * 4 * 4.0);
  // The ellipse grows as N^(1/3) at a fixed shape: 8 times the load doubles c, so f11 and f33
  // grow 4 times, f12 8 times, f22 16 times.
  const Parameters p = thesis();
  const HertzKalkerCreep creep(p);
  const WheelContact c{p.wheel_radius, p.roller_radius, 0.05};
  const CreepCoefficients one = creep.at(c, 100.0), eight = creep.at(c, 800.0);
  EXPECT_NEAR(eight.f11 / one.f11, 4.0, 1e-12);
  EXPECT_NEAR(eight.f12 / one.f12, 8.0, 1e-12);
  EXPECT_NEAR(eight.f22 / one.f22, 16.0, 1e-12);
  EXPECT_NEAR(eight.f33 / one.f33, 4.0, 1e-12);
}

TEST(HertzKalkerCreep, FlangeContactUnloadedWheelsAndBadInput) {
  const Parameters p = thesis();
  const HertzKalkerCreep creep(p);
  // In flange contact (delta = 1.15 rad) the rolling curvature cos(delta)/r falls, so the
  // ellipse lengthens along the rolling direction (a/b 1.10 -> about 1.5), and f33/f11, which is
  // C11/C22, falls with it (Kalker's C11/C22 at nu = 0.25 decreases with a/b: 1.12 at a/b = 1,
  // 1.09 at 1.25).
  const WheelContact tread{p.wheel_radius, p.roller_radius, 0.05};
  const WheelContact flange{p.wheel_radius * 1.02, p.roller_radius, 1.15};
  const auto ellipse = [&](const WheelContact& c) {
    return hertzEllipse(wheelRollerCurvatures(c, 0.0, p.rail_crown_radius), p.load_per_wheel,
                        p.youngs_modulus, p.poisson_ratio);
  };
  const ContactEllipse et = ellipse(tread), ef = ellipse(flange);
  EXPECT_NEAR(et.a / et.b, 1.10, 0.01);
  EXPECT_GT(ef.a / ef.b, 1.4);
  const CreepCoefficients t = creep.at(tread, p.load_per_wheel);
  const CreepCoefficients f = creep.at(flange, p.load_per_wheel);
  EXPECT_LT(f.f33 / f.f11, t.f33 / t.f11);
  const KalkerCoefficients kf = kalkerCoefficients(ef.a / ef.b, p.poisson_ratio);
  EXPECT_NEAR(f.f33 / f.f11, kf.c11 / kf.c22, 1e-12);
  const CreepCoefficients none = creep.at(tread, 0.0);
  EXPECT_EQ(none.f11, 0.0);
  EXPECT_EQ(none.f22, 0.0);
  EXPECT_EQ(creep.at(tread, -5.0).f33, 0.0);
  EXPECT_THROW(creep.at(tread, std::numeric_limits<double>::quiet_NaN()), std::domain_error);
  EXPECT_THROW(creep.at(tread, std::numeric_limits<double>::infinity()), std::domain_error);
  Parameters bad = p;
  bad.youngs_modulus = 0;
  EXPECT_THROW(HertzKalkerCreep{bad}, InputError);
  bad = p;
  bad.poisson_ratio = 0.7;
  EXPECT_THROW(HertzKalkerCreep{bad}, InputError);
}
