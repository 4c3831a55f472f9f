// One-step methods for y' = f(t, y) on fixed-size Eigen vectors, free of any model: classical
// RK4, and Dormand-Prince 5(4) with its embedded error estimate and 4th-order dense output
// (Dormand and Prince 1980; Hairer, Norsett and Wanner, Solving ODEs I, 2nd ed., II.5 and
// II.6, the coefficients of their DOPRI5 code). No allocation: everything is fixed-size.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace rrw::ode {

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;

// Classical fourth-order Runge-Kutta (Hairer-Norsett-Wanner Table II.1.2, right), given
// k1 = f(t, y). Returns y(t + h).
template <int N, class F>
Vec<N> rk4Step(F&& f, double t, const Vec<N>& y, const Vec<N>& k1, double h) {
  const Vec<N> k2 = f(t + 0.5 * h, (y + 0.5 * h * k1).eval());
  const Vec<N> k3 = f(t + 0.5 * h, (y + 0.5 * h * k2).eval());
  const Vec<N> k4 = f(t + h, (y + h * k3).eval());
  return y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// Cubic Hermite interpolant on [t0, t0 + h] from the end values and slopes, at theta in [0, 1]
// (third-order accurate: the dense output used with RK4).
template <int N>
Vec<N> hermite(const Vec<N>& y0, const Vec<N>& f0, const Vec<N>& y1, const Vec<N>& f1, double h,
               double theta) {
  const double t2 = theta * theta, t3 = t2 * theta;
  return (2 * t3 - 3 * t2 + 1) * y0 + (t3 - 2 * t2 + theta) * h * f0 + (-2 * t3 + 3 * t2) * y1 +
         (t3 - t2) * h * f1;
}

template <int N>
struct Dp5Step {
  Vec<N> y1;  // 5th-order solution at t + h
  Vec<N> k7;  // f(t + h, y1): the next step's k1 (first same as last)
  Vec<N> error;  // y1 minus the embedded 4th-order solution
  Vec<N> r1, r2, r3, r4, r5;  // dense-output coefficients (DOPRI5's rcont1..5)
};

// One Dormand-Prince step of size h from (t, y) with k1 = f(t, y).
template <int N, class F>
Dp5Step<N> dp5Step(F&& f, double t, const Vec<N>& y, const Vec<N>& k1, double h) {
  constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  constexpr double a21 = 1.0 / 5;
  constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                   a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                   a65 = -5103.0 / 18656;
  constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                   a76 = 11.0 / 84;
  // b - b_hat (5th minus 4th order weights).
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                   e6 = 22.0 / 525, e7 = -1.0 / 40;
  // Dense output (Hairer-Norsett-Wanner II.6, DOPRI5 CONTD5).
  constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                   d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                   d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;

  const Vec<N> k2 = f(t + c2 * h, (y + h * a21 * k1).eval());
  const Vec<N> k3 = f(t + c3 * h, (y + h * (a31 * k1 + a32 * k2)).eval());
  const Vec<N> k4 = f(t + c4 * h, (y + h * (a41 * k1 + a42 * k2 + a43 * k3)).eval());
  const Vec<N> k5 = f(t + c5 * h, (y + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4)).eval());
  const Vec<N> k6 =
      f(t + h, (y + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5)).eval());
  Dp5Step<N> s;
  s.y1 = y + h * (a71 * k1 + a73 * k3 + a74 * k4 + a75 * k5 + a76 * k6);
  s.k7 = f(t + h, s.y1);
  s.error = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * s.k7);
  s.r1 = y;
  s.r2 = s.y1 - y;
  s.r3 = h * k1 - s.r2;
  s.r4 = s.r2 - h * s.k7 - s.r3;
  s.r5 = h * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * s.k7);
  return s;
}

// The dense output of a Dormand-Prince step at theta = (t - t0)/h in [0, 1] (4th order).
template <int N>
Vec<N> dp5Dense(const Dp5Step<N>& s, double theta) {
  const double u = 1.0 - theta;
  return s.r1 + theta * (s.r2 + u * (s.r3 + theta * (s.r4 + u * s.r5)));
}

// Hairer's weighted RMS error norm: sqrt(mean((e_i / (atol_i + rtol max(|y0_i|, |y1_i|)))^2)).
template <int N>
double errorNorm(const Vec<N>& e, const Vec<N>& y0, const Vec<N>& y1, double rtol,
                 const Vec<N>& atol) {
  const Vec<N> scale = atol + rtol * y0.cwiseAbs().cwiseMax(y1.cwiseAbs());
  return std::sqrt((e.cwiseQuotient(scale)).squaredNorm() / N);
}

}  // namespace rrw::ode
