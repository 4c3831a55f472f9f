#include "rrw/decay_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace rrw {

std::vector<Extremum> findExtrema(std::span<const double> t, std::span<const double> x,
                                  double t_from) {
  std::vector<Extremum> out;
  bool lastWasMax = false;
  const std::size_t n = std::min(t.size(), x.size());
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (t[i] < t_from) continue;
    const double dl = x[i] - x[i - 1], dr = x[i + 1] - x[i];
    const bool isMax = dl > 0 && dr <= 0, isMin = dl < 0 && dr >= 0;
    if (!isMax && !isMin) continue;
    // Vertex of the parabola through the three samples (uniform or not).
    const double t0 = t[i - 1], t1 = t[i], t2 = t[i + 1];
    const double d1 = (x[i] - x[i - 1]) / (t1 - t0), d2 = (x[i + 1] - x[i]) / (t2 - t1);
    const double curv = (d2 - d1) / (t2 - t0);  // half the second derivative
    Extremum e{t1, x[i]};
    if (curv != 0) {
      // x(s) = x1 + slope (s - t1) + curv (s - t0)(s - t1) ... written about t1:
      const double slope = d1 + curv * (t1 - t0);
      const double dt = -slope / (2 * curv);
      if (std::abs(dt) <= (t2 - t0)) e = {t1 + dt, x[i] + slope * dt + curv * dt * dt};
    }
    // Keep them alternating: a flat top can give two of a kind in a row; keep the larger.
    if (!out.empty() && lastWasMax == isMax) {
      if (isMax ? e.x > out.back().x : e.x < out.back().x) out.back() = e;
      continue;
    }
    lastWasMax = isMax;
    out.push_back(e);
  }
  return out;
}

DecayFit fitDecayingSinusoid(std::span<const double> t, std::span<const double> x,
                             double t_from) {
  DecayFit f;
  const std::size_t n = std::min(t.size(), x.size());
  const std::vector<Extremum> ext = findExtrema(t, x, t_from);
  f.extrema = static_cast<int>(ext.size());
  if (ext.size() < 3) {
    f.problem = "fewer than three extrema to fit";
    return f;
  }
  // Starting values. Offset: the mean of successive extrema's midpoints.
  double c = 0;
  for (std::size_t i = 1; i < ext.size(); ++i) c += 0.5 * (ext[i].x + ext[i - 1].x);
  c /= static_cast<double>(ext.size() - 1);
  const double halfPeriod = (ext.back().t - ext.front().t) / static_cast<double>(ext.size() - 1);
  double w = std::numbers::pi / halfPeriod;
  double sigma = 0;
  {  // least-squares slope of log|extremum - c| against time
    double st = 0, sy = 0, stt = 0, sty = 0;
    int m = 0;
    for (const Extremum& e : ext) {
      const double a = std::abs(e.x - c);
      if (!(a > 0)) continue;
      const double y = std::log(a);
      st += e.t, sy += y, stt += e.t * e.t, sty += e.t * y;
      ++m;
    }
    const double den = m * stt - st * st;
    if (m >= 2 && den > 0) sigma = -(m * sty - st * sy) / den;
  }
  const double t0 = ext.front().t;  // the fit's time origin: the first extremum

  using Vec5 = Eigen::Matrix<double, 5, 1>;
  using Mat5 = Eigen::Matrix<double, 5, 5>;
  // Amplitude from the first extremum at phase 0.
  Vec5 p;
  p << ext.front().x - c, 0.0, c, sigma, w;  // a, b, c, sigma, omega_d
  auto residualNorm = [&](const Vec5& q, Mat5* JtJ, Vec5* Jtr) {
    double ss = 0;
    if (JtJ) JtJ->setZero(), Jtr->setZero();
    for (std::size_t i = 0; i < n; ++i) {
      if (t[i] < t_from) continue;
      const double s = t[i] - t0;
      const double e = std::exp(-q[3] * s), cs = std::cos(q[4] * s), sn = std::sin(q[4] * s);
      const double osc = e * (q[0] * cs + q[1] * sn);
      const double r = x[i] - (osc + q[2]);
      ss += r * r;
      if (JtJ) {
        Vec5 j;
        j << e * cs, e * sn, 1.0, -s * osc, e * s * (-q[0] * sn + q[1] * cs);
        *JtJ += j * j.transpose();
        *Jtr += j * r;
      }
    }
    return ss;
  };
  double lambda = 1e-6;
  Mat5 JtJ;
  Vec5 Jtr;
  double ss = residualNorm(p, &JtJ, &Jtr);
  for (f.iterations = 0; f.iterations < 100; ++f.iterations) {
    Mat5 A = JtJ;
    A.diagonal() *= 1 + lambda;
    const Vec5 dp = A.ldlt().solve(Jtr);
    const Vec5 trial = p + dp;
    const double ssTrial = residualNorm(trial, nullptr, nullptr);
    if (std::isfinite(ssTrial) && ssTrial <= ss) {
      const bool converged = dp.cwiseAbs().maxCoeff() <=
                             1e-12 * std::max(1.0, p.cwiseAbs().maxCoeff()) || ss - ssTrial <= 1e-15 * ss;
      p = trial;
      ss = residualNorm(p, &JtJ, &Jtr);
      lambda = std::max(lambda / 10, 1e-12);
      if (converged) break;
    } else {
      lambda *= 10;
      if (lambda > 1e8) break;
    }
  }
  std::size_t used = 0;
  for (std::size_t i = 0; i < n; ++i) used += t[i] >= t_from;
  if (!p.allFinite() || !(p[4] > 0)) {
    f.problem = "the fit did not converge";
    return f;
  }
  f.ok = true;
  f.decay_rate = p[3];
  f.damped_frequency = p[4];
  f.natural_frequency = std::hypot(p[3], p[4]);
  f.damping_ratio = p[3] / f.natural_frequency;
  f.amplitude = std::hypot(p[0], p[1]);
  f.offset = p[2];
  f.rms_residual = std::sqrt(ss / static_cast<double>(std::max<std::size_t>(used, 1)));
  return f;
}

}  // namespace rrw
