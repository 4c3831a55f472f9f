// Fits an exponentially decaying sinusoid to a sampled response, as the thesis fitted its
// measurements and its recommendation 3 asks of the nonlinear model (4.5, 6.2):
//
//   x(t) = exp(-sigma t') (a cos(omega_d t') + b sin(omega_d t')) + c,   t' = t - t_from
//
// by Gauss-Newton on all five parameters (with a Levenberg-Marquardt safeguard), started from the
// extrema of the record: omega_d from their spacing (half periods), sigma from the slope of the
// log of their magnitudes. Then zeta = sigma / omega_n and omega_n = sqrt(sigma^2 + omega_d^2).
#pragma once

#include <span>
#include <string>
#include <vector>

namespace rrw {

struct Extremum {
  double t, x;  // refined by a parabola through the three samples around it
};

// Alternating local maxima and minima of a sampled signal, from t_from on.
std::vector<Extremum> findExtrema(std::span<const double> t, std::span<const double> x,
                                  double t_from = 0);

struct DecayFit {
  bool ok = false;
  std::string problem;  // why not, when !ok
  double damping_ratio = 0;      // zeta
  double natural_frequency = 0;  // omega_n, rad/s
  double damped_frequency = 0;   // omega_d, rad/s
  double decay_rate = 0;         // sigma, 1/s (negative: growing)
  double amplitude = 0;          // sqrt(a^2 + b^2) at t_from
  double offset = 0;             // c
  double rms_residual = 0;
  int extrema = 0;  // used for the starting values
  int iterations = 0;
};

// Uses the samples with t >= t_from. Needs at least three extrema after t_from.
DecayFit fitDecayingSinusoid(std::span<const double> t, std::span<const double> x,
                             double t_from = 0);

}  // namespace rrw
