#include "rrw/live_classification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "rrw/oscillation_extrema.hpp"

namespace rrw {

namespace {

// Half peak-to-peak of x over indices [first, last).
double halfRange(std::span<const double> x, std::size_t first, std::size_t last) {
  if (first >= last) return 0;
  const auto [lo, hi] = std::minmax_element(x.begin() + static_cast<std::ptrdiff_t>(first),
                                            x.begin() + static_cast<std::ptrdiff_t>(last));
  return 0.5 * (*hi - *lo);
}

std::size_t firstAtOrAfter(std::span<const double> t, double from) {
  return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), from) - t.begin());
}

}  // namespace

LiveClassification classifyLiveWindow(std::span<const double> t, std::span<const double> x,
                                      std::span<const bool> flange,
                                      const LiveClassifierSettings& s) {
  LiveClassification c;
  const std::size_t n = std::min({t.size(), x.size(), flange.size()});
  if (n < 3) return c;
  t = t.first(n);
  x = x.first(n);
  const double end = t[n - 1];
  const std::size_t last = firstAtOrAfter(t, end - s.window);
  const std::size_t middle = firstAtOrAfter(t, end - 0.5 * s.window);
  c.amplitude = halfRange(x, last, n);
  // Frequency as hunting_analysis: pi over the mean spacing of alternating extrema.
  const auto ext = findExtrema(t.subspan(last), x.subspan(last));
  if (ext.size() >= 2) {
    const double half = (ext.back().t - ext.front().t) / static_cast<double>(ext.size() - 1);
    if (half > 0) c.frequency = std::numbers::pi / half;
  }
  const bool flanged =
      std::any_of(flange.begin() + static_cast<std::ptrdiff_t>(last),
                  flange.begin() + static_cast<std::ptrdiff_t>(n), [](bool f) { return f; });
  if (flanged) {
    c.cls = LiveClass::FlangeContact;
    return c;
  }
  if (c.amplitude < s.centred_amplitude) return c;  // Stable, centred
  // Dying out: the window's second half swings less than its first (a kick's response shows it
  // within one window, where comparing whole windows would wait for two).
  if (halfRange(x, middle, n) < s.decay_ratio * halfRange(x, last, middle)) {
    c.decaying = true;
    return c;
  }
  c.cls = LiveClass::SmallAmplitudeHunting;
  return c;
}

}  // namespace rrw
