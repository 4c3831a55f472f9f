// Putting a recording beside a simulated run: where the held truck was let go, the time shift
// that lines the two up best, and what is left after subtracting the simulation.
//
// Convention everywhere here: a shift s draws the recording's sample at time t at t + s on the
// simulation's clock. A simulated run starts at its release (linearResponse, runNonlinear: the
// initial state at t = 0), so aligning by the release point is s = t_sim0 - t_release.
//
// All three are pure functions on spans of doubles (a channel of a Recording, a coordinate of a
// TimeHistory copied out); none allocates more than a bounded grid, so a 10-million-row
// recording costs time, not memory.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace rrw {

// ---- release point ----------------------------------------------------------------------------
// The synthetic and the rig's recordings hold the truck still, then let it go (thesis 4.5: the
// truck was displaced and released). Before the release the signal is a constant plus noise;
// after it, the truck starts from rest under a non-zero restoring force, so its displacement
// leaves the held level as a parabola, dev(t) = a (t - t_r)^2 (zero velocity, finite
// acceleration). The detector:
//   1. takes the baseline and noise from the first `baseline_fraction` of the record (median and
//      1.4826 MAD, the robust estimate of a Gaussian's standard deviation);
//   2. finds where |dev| first exceeds an upper level (`upper_level` of the record's largest
//      deviation) and walks back to where it last was below a lower level (the larger of
//      `noise_multiple` sigma and `lower_level` of the largest deviation);
//   3. fits sqrt(|dev|) = sqrt(a) (t - t_r) by least squares to the samples between the levels
//      and returns t_r (the straight line's zero).
// Nothing when the record is too short (< 20 samples) or never leaves its noise band (largest
// deviation < 10 sigma), or when the fit has no positive slope.
struct ReleaseDetectOptions {
  double baseline_fraction = 0.05;  // of the samples, at least 5 of them
  double noise_multiple = 6;
  double lower_level = 0.04;  // of the largest deviation
  double upper_level = 0.25;  // of the largest deviation; the parabola holds to about there
};
std::optional<double> detectReleaseTime(std::span<const double> t, std::span<const double> y,
                                        const ReleaseDetectOptions& options = {});

// ---- cross-correlation ------------------------------------------------------------------------
// The shift s in [min_shift, max_shift] that maximises the Pearson correlation between rec(t)
// and sim(t + s) over their overlap. Both signals are linearly interpolated onto uniform grids
// of one step (the recording's median sample interval, coarsened so that the grid has at most
// `max_grid` points and grid points times lags stay under 2e8), the correlation is evaluated at
// every whole lag whose overlap covers at least half of the shorter signal, and the best lag is
// refined by the parabola through it and its neighbours (sub-sample resolution).
struct ShiftEstimate {
  double shift = 0;  // s
  double correlation = 0;  // Pearson coefficient at the best whole lag, in [-1, 1]
  double step = 0;  // s, the grid step (the resolution before refinement)
};
// Nothing when either signal has fewer than 4 samples, the range admits no lag with enough
// overlap, or a signal is constant over every overlap. Times must increase.
std::optional<ShiftEstimate> crossCorrelationShift(std::span<const double> t_rec,
                                                   std::span<const double> y_rec,
                                                   std::span<const double> t_sim,
                                                   std::span<const double> y_sim, double min_shift,
                                                   double max_shift,
                                                   std::size_t max_grid = std::size_t{1} << 16);

// ---- residual ---------------------------------------------------------------------------------
// Recording minus simulation after the shift, on a common time base: the recording's shifted
// sample times that fall inside the simulation's time span (every k-th of them, k the smallest
// stride that keeps at most `max_points`), the simulation linearly interpolated there (exact at
// its samples). rms = sqrt(mean(residual^2)) over those points.
struct Residual {
  std::vector<double> t;  // on the simulation's clock, s
  std::vector<double> value;  // rec - sim, in the signals' units
  double rms = 0;
};
// Empty (rms 0) when the shifted recording and the simulation do not overlap.
Residual recordingResidual(std::span<const double> t_rec, std::span<const double> y_rec,
                           double shift, std::span<const double> t_sim,
                           std::span<const double> y_sim, std::size_t max_points = 200000);

}  // namespace rrw
