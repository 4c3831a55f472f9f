// The Hertz contact ellipse of a wheel on its roller (Timoshenko & Goodier, "Theory of
// Elasticity", 2nd ed., 1951, Art. 125; NLINMOD CREEP / FAST1).
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "rrw/contact_mechanics.hpp"

namespace rrw {
namespace {

// FAST1's table of Hertz's m and n against theta in degrees (the listing's ARG, VALM, VALN).
// The listing also runs "DO 15 I=1,13: ARG(I+10) = 25 + 5 I" after filling ARG: that rewrites
// ARG(11..23) with 30, 35, ..., 90, the values already there, so it changes nothing.
constexpr std::array<double, 23> kTheta = {0.5, 1,  1.5, 2,  3,  4,  6,  8,  10, 20, 30, 35,
                                           40,  45, 50,  55, 60, 65, 70, 75, 80, 85, 90};
constexpr std::array<double, 23> kM = {61.4,  36.89, 27.48, 22.26, 16.5,  13.31, 9.79,  7.86,
                                       6.604, 3.813, 2.731, 2.397, 2.136, 1.926, 1.754, 1.611,
                                       1.486, 1.378, 1.284, 1.202, 1.128, 1.061, 1.0};
constexpr std::array<double, 23> kN = {.1018, .1314, .1522, .1691, .1964, .2188, .2552, .285,
                                       .3112, .4123, .493,  .53,   .567,  .604,  .641,  .678,
                                       .717,  .759,  .802,  .846,  .893,  .944,  1.0};

void requireFinitePositive(double v, const char* what) {
  if (!(std::isfinite(v) && v > 0))
    throw std::domain_error(std::string(what) + " must be finite and > 0, got " +
                            std::to_string(v));
}

}  // namespace

PrincipalCurvatures wheelRollerCurvatures(const WheelContact& contact,
                                          double wheel_profile_curvature, double crown_radius) {
  requireFinitePositive(contact.wheel_radius, "wheel radius");
  requireFinitePositive(contact.roller_radius, "roller radius");
  requireFinitePositive(crown_radius, "crown radius");
  // FAST1: SMRI = COS(CTANGL)/SMR, ROLRI = 1/RRAD; RINV, RPINV = 1/R_c.
  return {std::cos(contact.contact_angle) / contact.wheel_radius + 1.0 / contact.roller_radius,
          wheel_profile_curvature + 1.0 / crown_radius};
}

HertzSums hertzSums(const PrincipalCurvatures& k) {
  // With parallel axes the principal planes coincide, and A, B are half the smaller and half the
  // larger of the two curvature sums: A + B = (k_x + k_y)/2, B - A = |k_x - k_y|/2.
  return {0.5 * (k.rolling + k.transverse), 0.5 * std::abs(k.rolling - k.transverse)};
}

double hertzAngle(const HertzSums& s) {
  if (!(s.a_plus_b > 0)) throw std::domain_error("Hertz contact needs A + B > 0");
  return std::acos(std::min(1.0, s.b_minus_a / s.a_plus_b));
}

HertzCoefficients hertzCoefficients(double theta) {
  // The listing converts with 57.3 deg/rad; the exact 180/pi differs by 7e-5 relative.
  const double deg = theta * 180.0 / std::numbers::pi;
  if (!(deg >= kTheta.front() && deg <= kTheta.back() + 1e-9))
    throw std::domain_error("Hertz angle " + std::to_string(deg) +
                            " deg is outside the m, n table (0.5 to 90 deg)");
  std::size_t j = 1;
  while (j + 1 < kTheta.size() && deg > kTheta[j]) ++j;
  // SLI: linear between the bracketing entries.
  const double t = std::min(1.0, (deg - kTheta[j - 1]) / (kTheta[j] - kTheta[j - 1]));
  return {kM[j - 1] + t * (kM[j] - kM[j - 1]), kN[j - 1] + t * (kN[j] - kN[j - 1])};
}

ContactEllipse hertzEllipse(const PrincipalCurvatures& k, double normal_load,
                            double youngs_modulus, double poisson_ratio) {
  requireFinitePositive(normal_load, "normal load");
  requireFinitePositive(youngs_modulus, "Young's modulus");
  if (!(poisson_ratio >= 0 && poisson_ratio <= 0.5))
    throw std::domain_error("Poisson's ratio must lie in [0, 0.5]");
  const HertzSums s = hertzSums(k);
  const HertzCoefficients mn = hertzCoefficients(hertzAngle(s));
  // Timoshenko & Goodier (Art. 125): k1 + k2 = 2 (1 - nu^2)/(pi E) for two bodies of one material.
  const double k12 =
      2.0 * (1.0 - poisson_ratio * poisson_ratio) / (std::numbers::pi * youngs_modulus);
  const double scale = std::cbrt(0.75 * std::numbers::pi * normal_load * k12 / s.a_plus_b);
  const double major = mn.m * scale, minor = mn.n * scale;
  // The major axis lies along the direction of the smaller curvature sum.
  if (k.rolling <= k.transverse) return {major, minor};
  return {minor, major};
}

}  // namespace rrw
