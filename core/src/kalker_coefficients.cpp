// Kalker's linear creep coefficients C11, C22, C23, C33 (J. J. Kalker, "On the rolling contact
// of two elastic bodies in the presence of dry friction", thesis, Delft 1967, its table of
// C_ij; Wear 11, 1968, pp. 421-430) as FAST1's CONST subroutine evaluates them.
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "rrw/contact_mechanics.hpp"

namespace rrw {
namespace {

// a/b of the table's columns: a/b = 0.1 .. 1 and b/a = 0.9 .. 0.1 of Kalker's table, plus 11,
// whose column FAST1 filled from the asymptotic expansions below (they give 11.079, 12.010,
// 13.108 | 11.079, 13.383, 16.883 | 13.722, 16.340, 20.192 | 0.785, 0.552, 0.208 there), so that
// the table joins the expansions at a/b = 11.
constexpr std::array<double, 20> kAOverB = {0.1, 0.2, 0.3, 0.4, 0.5,      0.6,  0.7,
                                            0.8, 0.9, 1.0, 1.111111, 1.25,     1.428571,
                                            1.666667, 2.0, 2.5, 3.333333, 5.0,  10.0, 11.0};

// Per column: C11, C22, C23, C33, each at nu = 0, 0.25, 0.5 (CONST's D1..D4 in DATA order).
using Column = std::array<double, 12>;
constexpr std::array<Column, 20> kTable = {{
    {2.51, 3.31, 4.85, 2.51, 2.52, 2.53, .334, .473, .731, 6.42, 8.28, 11.7},
    {2.59, 3.37, 4.81, 2.59, 2.63, 2.66, .483, .603, .809, 3.46, 4.27, 5.66},
    {2.68, 3.44, 4.80, 2.68, 2.75, 2.81, .607, .715, .889, 2.49, 2.96, 3.72},
    {2.78, 3.53, 4.82, 2.78, 2.88, 2.98, .720, .823, .977, 2.02, 2.32, 2.77},
    {2.88, 3.62, 4.83, 2.88, 3.01, 3.14, .827, .929, 1.07, 1.74, 1.93, 2.22},
    {2.98, 3.72, 4.91, 2.98, 3.14, 3.31, .930, 1.03, 1.18, 1.56, 1.68, 1.86},
    {3.09, 3.81, 4.97, 3.09, 3.28, 3.48, 1.03, 1.14, 1.29, 1.43, 1.50, 1.60},
    {3.19, 3.91, 5.05, 3.19, 3.41, 3.65, 1.13, 1.25, 1.40, 1.34, 1.37, 1.42},
    {3.29, 4.01, 5.12, 3.29, 3.54, 3.82, 1.23, 1.36, 1.51, 1.27, 1.27, 1.27},
    {3.40, 4.12, 5.20, 3.40, 3.67, 3.98, 1.33, 1.47, 1.63, 1.21, 1.19, 1.16},
    {3.51, 4.22, 5.30, 3.51, 3.81, 4.16, 1.44, 1.59, 1.77, 1.16, 1.11, 1.06},
    {3.65, 4.36, 5.42, 3.65, 3.99, 4.39, 1.58, 1.75, 1.94, 1.10, 1.04, .954},
    {3.82, 4.54, 5.58, 3.82, 4.21, 4.67, 1.76, 1.95, 2.18, 1.05, .965, .852},
    {4.06, 4.78, 5.80, 4.06, 4.50, 5.04, 2.01, 2.23, 2.50, 1.01, .892, .751},
    {4.37, 5.10, 6.11, 4.37, 4.90, 5.56, 2.35, 2.62, 2.96, .958, .819, .650},
    {4.84, 5.57, 6.57, 4.84, 5.48, 6.31, 2.88, 3.24, 3.70, .912, .747, .549},
    {5.57, 6.34, 7.34, 5.57, 6.40, 7.51, 3.79, 4.32, 5.01, .868, .674, .446},
    {6.96, 7.78, 8.82, 6.96, 8.14, 9.79, 5.72, 6.63, 7.89, .828, .601, .341},
    {10.7, 11.7, 12.9, 10.7, 12.8, 16.0, 12.2, 14.6, 18.0, .795, .562, .228},
    {11.08, 12.01, 13.10, 11.08, 13.38, 16.90, 13.72, 16.34, 20.20, .785, .552, .208},
}};

// The quadratic in nu through (0, c0), (0.25, c1), (0.5, c2): CONST's
// AL NU^2 + BE NU + c0 with AL = 8 (c2 - 2 c1 + c0), BE = 2 (-c2 + 4 c1 - 3 c0), which is the
// Lagrange polynomial on those nodes written in monomials.
double quadraticInNu(double c0, double c1, double c2, double nu) {
  const double al = 8.0 * (c2 - 2.0 * c1 + c0);
  const double be = 2.0 * (-c2 + 4.0 * c1 - 3.0 * c0);
  return (al * nu + be) * nu + c0;
}

// Kalker's expansions for the slender ellipse, g = b/a -> 0, Lambda = ln(16/g^2) (CONST, label
// 14); 1.613706 is 3 - ln 4.
KalkerCoefficients slenderEllipse(double a_over_b, double nu) {
  const double pi = std::numbers::pi;
  const double g = 1.0 / a_over_b;
  const double lam = std::log(16.0 / (g * g));
  const double k = 3.0 - std::log(4.0);
  KalkerCoefficients c;
  c.c11 = 2.0 * pi / (g * (lam - 2.0 * nu)) * (1.0 + k / (lam - 2.0 * nu));
  const double d22 = 2.0 * nu + lam * (1.0 - nu);
  c.c22 = 2.0 * pi * (1.0 + k * (1.0 - nu) / d22) / (g * d22);
  c.c23 = 2.0 * pi / (3.0 * g * std::sqrt(g) * ((1.0 - nu) * lam - 2.0 + 4.0 * nu));
  c.c33 = pi / 4.0 * (lam * (1.0 - 2.0 * nu) - 2.0 + 6.0 * nu) /
          (lam * (1.0 - nu) - 2.0 + 4.0 * nu);
  return c;
}

}  // namespace

KalkerCoefficients kalkerCoefficients(double a_over_b, double poisson_ratio) {
  const double nu = poisson_ratio;
  if (!(nu >= 0 && nu <= 0.5))
    throw std::domain_error("Poisson's ratio " + std::to_string(nu) + " is outside [0, 0.5]");
  if (!std::isfinite(a_over_b) || !(a_over_b >= kAOverB.front()))
    throw std::domain_error("a/b = " + std::to_string(a_over_b) +
                            " is outside Kalker's table (a/b >= 0.1)");
  if (a_over_b > kAOverB.back()) return slenderEllipse(a_over_b, nu);
  // The first column with a/b <= its value, and its left neighbour (CONST, labels 15-30).
  std::size_t j = 1;
  while (j + 1 < kAOverB.size() && a_over_b > kAOverB[j]) ++j;
  const double t = (a_over_b - kAOverB[j - 1]) / (kAOverB[j] - kAOverB[j - 1]);
  std::array<double, 12> d{};
  for (std::size_t i = 0; i < d.size(); ++i)
    d[i] = kTable[j - 1][i] + (kTable[j][i] - kTable[j - 1][i]) * t;
  return {quadraticInNu(d[0], d[1], d[2], nu), quadraticInNu(d[3], d[4], d[5], nu),
          quadraticInNu(d[6], d[7], d[8], nu), quadraticInNu(d[9], d[10], d[11], nu)};
}

CreepCoefficients creepCoefficients(const ContactEllipse& e, double shear_modulus,
                                    const KalkerCoefficients& c) {
  // FAST1 after its OCR/unit damage is undone: the listing prints C*C for all four and divides
  // f12 by 12 and f22 by 144 (in -> ft); the dimensions need c^3 and c^4 (f12 is a force times
  // a length, f22 a force times an area), and in SI no conversion factor remains.
  const double c2 = e.a * e.b;
  const double c1 = std::sqrt(c2);
  return {shear_modulus * c2 * c.c22, shear_modulus * c2 * c1 * c.c23,
          shear_modulus * c2 * c2 * c.c33, shear_modulus * c2 * c.c11};
}

}  // namespace rrw
