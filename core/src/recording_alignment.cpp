#include "rrw/recording_alignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rrw {

namespace {

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  const double upper = *mid;
  const double lower = *std::max_element(v.begin(), mid);
  return 0.5 * (lower + upper);
}

// Linear interpolation of (t, y) at times t0 + i dt, i < n, walking forward (t increasing);
// outside [t.front, t.back] the value is NaN, so callers can tell the signal is absent there.
std::vector<double> resampleUniform(std::span<const double> t, std::span<const double> y, double t0,
                                    double dt, std::size_t n) {
  std::vector<double> out(n, std::numeric_limits<double>::quiet_NaN());
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = t0 + static_cast<double>(i) * dt;
    if (x < t.front() || x > t.back()) continue;
    while (k + 1 < t.size() && t[k + 1] < x) ++k;
    if (k + 1 >= t.size()) {
      out[i] = y.back();
      continue;
    }
    const double w = (x - t[k]) / (t[k + 1] - t[k]);
    out[i] = (1 - w) * y[k] + w * y[k + 1];
  }
  return out;
}

double medianStep(std::span<const double> t) {
  // The first few thousand intervals say the sample rate; a recording is regularly sampled.
  const std::size_t m = std::min<std::size_t>(t.size() - 1, 4096);
  std::vector<double> d(m);
  for (std::size_t i = 0; i < m; ++i) d[i] = t[i + 1] - t[i];
  return median(std::move(d));
}

}  // namespace

std::optional<double> detectReleaseTime(std::span<const double> t, std::span<const double> y,
                                        const ReleaseDetectOptions& options) {
  const std::size_t n = std::min(t.size(), y.size());
  if (n < 20) return std::nullopt;
  const std::size_t m = std::max<std::size_t>(
      5, static_cast<std::size_t>(options.baseline_fraction * static_cast<double>(n)));
  const std::vector<double> head(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(m));
  const double base = median(head);
  std::vector<double> absDev(m);
  for (std::size_t i = 0; i < m; ++i) absDev[i] = std::abs(head[i] - base);
  const double sigma = 1.4826 * median(std::move(absDev));

  double peak = 0;
  for (std::size_t i = 0; i < n; ++i) peak = std::max(peak, std::abs(y[i] - base));
  if (peak <= 0 || peak < 10 * sigma) return std::nullopt;

  const double upper = options.upper_level * peak;
  const double lower = std::max(options.noise_multiple * sigma, options.lower_level * peak);
  if (lower >= upper) return std::nullopt;
  std::size_t i2 = 0;
  while (i2 < n && std::abs(y[i2] - base) < upper) ++i2;
  if (i2 >= n) return std::nullopt;
  const double sign = y[i2] > base ? 1.0 : -1.0;
  std::size_t i1 = i2;
  while (i1 > 0 && sign * (y[i1 - 1] - base) >= lower) --i1;
  // Samples i1 .. i2-1 lie between the levels (and i2 just above the upper one): regress
  // sqrt(dev) on t through them.
  double sw = 0, st = 0, sr = 0, stt = 0, str = 0;
  for (std::size_t i = i1; i <= i2; ++i) {
    const double dev = std::max(0.0, sign * (y[i] - base));
    const double r = std::sqrt(dev);
    sw += 1;
    st += t[i];
    sr += r;
    stt += t[i] * t[i];
    str += t[i] * r;
  }
  if (sw < 2) return std::nullopt;
  const double denom = sw * stt - st * st;
  if (denom <= 0) return std::nullopt;
  const double slope = (sw * str - st * sr) / denom;
  const double intercept = (sr - slope * st) / sw;
  if (!(slope > 0)) return std::nullopt;
  return std::clamp(-intercept / slope, t.front(), t[i2]);
}

std::optional<ShiftEstimate> crossCorrelationShift(std::span<const double> t_rec,
                                                   std::span<const double> y_rec,
                                                   std::span<const double> t_sim,
                                                   std::span<const double> y_sim, double min_shift,
                                                   double max_shift, std::size_t max_grid) {
  if (t_rec.size() < 4 || t_sim.size() < 4 || y_rec.size() != t_rec.size() ||
      y_sim.size() != t_sim.size() || !(max_shift >= min_shift))
    return std::nullopt;
  const double spanRec = t_rec.back() - t_rec.front();
  const double spanSim = t_sim.back() - t_sim.front();
  if (!(spanRec > 0) || !(spanSim > 0)) return std::nullopt;

  double dt = medianStep(t_rec);
  if (!(dt > 0)) dt = spanRec / static_cast<double>(t_rec.size() - 1);
  max_grid = std::max<std::size_t>(max_grid, 16);
  auto gridSize = [&](double span) { return static_cast<std::size_t>(span / dt) + 1; };
  while (std::max(gridSize(spanRec), gridSize(spanSim)) > max_grid) dt *= 2;
  // Lags: s = base + L dt, the grids starting at the signals' first samples.
  const double base = t_sim.front() - t_rec.front();
  auto lagRange = [&] {
    return std::pair{static_cast<long long>(std::ceil((min_shift - base) / dt - 1e-9)),
                     static_cast<long long>(std::floor((max_shift - base) / dt + 1e-9))};
  };
  while (static_cast<double>(gridSize(spanRec)) *
             static_cast<double>(lagRange().second - lagRange().first + 1) >
         2e8)
    dt *= 2;
  const auto [lagLo, lagHi] = lagRange();
  if (lagHi < lagLo) return std::nullopt;

  const std::size_t nr = gridSize(spanRec), ns = gridSize(spanSim);
  const std::vector<double> r = resampleUniform(t_rec, y_rec, t_rec.front(), dt, nr);
  const std::vector<double> s = resampleUniform(t_sim, y_sim, t_sim.front(), dt, ns);
  const auto minOverlap = static_cast<long long>(std::min(nr, ns) / 2);

  auto pearson = [&](long long lag, bool& ok) {
    // Recording grid point i meets simulation grid point i + lag.
    const long long i0 = std::max<long long>(0, -lag);
    const long long i1 =
        std::min<long long>(static_cast<long long>(nr), static_cast<long long>(ns) - lag);
    ok = false;
    if (i1 - i0 < std::max<long long>(minOverlap, 4)) return 0.0;
    double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    for (long long i = i0; i < i1; ++i) {
      const double a = r[static_cast<std::size_t>(i)];
      const double b = s[static_cast<std::size_t>(i + lag)];
      if (std::isnan(a) || std::isnan(b)) continue;
      n += 1;
      sx += a;
      sy += b;
      sxx += a * a;
      syy += b * b;
      sxy += a * b;
    }
    if (n < 4) return 0.0;
    const double vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
    if (!(vx > 0) || !(vy > 0)) return 0.0;
    ok = true;
    return (sxy - sx * sy / n) / std::sqrt(vx * vy);
  };

  long long best = 0;
  double bestC = -std::numeric_limits<double>::infinity();
  for (long long lag = lagLo; lag <= lagHi; ++lag) {
    bool ok = false;
    const double c = pearson(lag, ok);
    if (ok && c > bestC) {
      bestC = c;
      best = lag;
    }
  }
  if (!std::isfinite(bestC)) return std::nullopt;
  // Sub-sample: the vertex of the parabola through the best lag and its two neighbours.
  double frac = 0;
  bool okL = false, okR = false;
  const double cl = pearson(best - 1, okL), cr = pearson(best + 1, okR);
  if (okL && okR) {
    const double curvature = cl - 2 * bestC + cr;
    if (curvature < 0) frac = std::clamp(0.5 * (cl - cr) / curvature, -0.5, 0.5);
  }
  ShiftEstimate e;
  e.shift = std::clamp(base + (static_cast<double>(best) + frac) * dt, min_shift, max_shift);
  e.correlation = bestC;
  e.step = dt;
  return e;
}

Residual recordingResidual(std::span<const double> t_rec, std::span<const double> y_rec,
                           double shift, std::span<const double> t_sim,
                           std::span<const double> y_sim, std::size_t max_points) {
  Residual out;
  const std::size_t n = std::min(t_rec.size(), y_rec.size());
  if (n == 0 || t_sim.empty() || y_sim.size() != t_sim.size()) return out;
  // The recording's samples inside the simulation's span, on its clock.
  const auto first = static_cast<std::size_t>(
      std::lower_bound(t_rec.begin(), t_rec.begin() + static_cast<std::ptrdiff_t>(n),
                       t_sim.front() - shift) -
      t_rec.begin());
  const auto last = static_cast<std::size_t>(
      std::upper_bound(t_rec.begin(), t_rec.begin() + static_cast<std::ptrdiff_t>(n),
                       t_sim.back() - shift) -
      t_rec.begin());
  if (last <= first) return out;
  max_points = std::max<std::size_t>(max_points, 1);
  const std::size_t stride = (last - first + max_points - 1) / max_points;
  out.t.reserve((last - first) / stride + 1);
  out.value.reserve(out.t.capacity());
  std::size_t k = 0;
  double ss = 0;
  for (std::size_t i = first; i < last; i += stride) {
    const double x = t_rec[i] + shift;
    while (k + 1 < t_sim.size() && t_sim[k + 1] <= x) ++k;
    double sim = y_sim[k];
    if (k + 1 < t_sim.size() && x > t_sim[k]) {
      const double w = (x - t_sim[k]) / (t_sim[k + 1] - t_sim[k]);
      sim = (1 - w) * y_sim[k] + w * y_sim[k + 1];
    }
    const double r = y_rec[i] - sim;
    out.t.push_back(x);
    out.value.push_back(r);
    ss += r * r;
  }
  out.rms = std::sqrt(ss / static_cast<double>(out.value.size()));
  return out;
}

}  // namespace rrw
