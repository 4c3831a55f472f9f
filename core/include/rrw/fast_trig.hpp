// Sine and cosine for the nonlinear model's angles (contact angles up to 1.15 rad on the flange,
// roll and yaw angles of a few hundredths), inlined so that an evaluation's six sine/cosine
// pairs cost a few multiplications each instead of six calls into libm (a fifth of a derivative
// evaluation's time went to glibc's sincos).
//
// The polynomials are fdlibm's __kernel_sin and __kernel_cos (Sun Microsystems, 1993) in the
// arrangement of musl's __sin.c and __cos.c: on |x| <= pi/4 their errors are below 2^-58 relative
// (the kernels' own bounds), so the results are within an ulp of the correctly rounded values,
// as glibc's. For pi/4 < |x| <= 1.5 the argument is reduced by pi/2 with fdlibm's two-part pi/2
// (__rem_pio2's first case: 33 + 53 bits), exact enough there because |x - pi/2| >= 0.07 leaves
// no cancellation. Anything else (larger angles, NaN) goes to std::sin and std::cos.
#pragma once

#include <cmath>

namespace rrw::fast_trig {

// sin(x + y) for |x| <= pi/4 and |y| a rounding of x (y: the reduced argument's tail; 0 for an
// unreduced argument, which takes fdlibm's shorter form).
inline double kernelSin(double x, double y) {
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  const double z = x * x, w = z * z;
  const double r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
  const double v = z * x;
  if (y == 0.0) return x + v * (S1 + z * r);
  return x - ((z * (0.5 * y - v * r) - y) - v * S1);
}

// cos(x + y), the same range.
inline double kernelCos(double x, double y) {
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double z = x * x, w = z * z;
  const double r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const double hz = 0.5 * z;
  const double u = 1.0 - hz;
  return u + (((1.0 - u) - hz) + (z * r - x * y));
}

struct SinCos {
  double sin, cos;
};

inline SinCos sinCos(double x) {
  constexpr double kPiOver4 = 0.785398163397448309616;
  // pi/2 = pio2_1 + pio2_1t to about 86 bits (fdlibm e_rem_pio2.c).
  constexpr double pio2_1 = 1.57079632673412561417e+00, pio2_1t = 6.07710050650619224932e-11;
  const double a = std::abs(x);
  if (a <= kPiOver4) return {kernelSin(x, 0.0), kernelCos(x, 0.0)};
  if (a <= 1.5) {
    // x = +-(pi/2 + r), r = (a - pio2_1) - pio2_1t split into head y0 and tail y1.
    const double z = a - pio2_1;
    const double y0 = z - pio2_1t;
    const double y1 = (z - y0) - pio2_1t;
    // sin(pi/2 + r) = cos r, cos(pi/2 + r) = -sin r; sin is odd, cos even.
    const double s = kernelCos(y0, y1), c = -kernelSin(y0, y1);
    return {x < 0 ? -s : s, c};
  }
  return {std::sin(x), std::cos(x)};
}

inline double sin(double x) {
  if (std::abs(x) <= 0.785398163397448309616) return kernelSin(x, 0.0);
  return sinCos(x).sin;
}

}  // namespace rrw::fast_trig
