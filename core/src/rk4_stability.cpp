#include "rrw/rk4_stability.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace rrw {

Rk4StabilityLimit rk4StabilityLimit(const StateMatrix& a) {
  Rk4StabilityLimit r;
  if (!a.allFinite()) return r;  // max_step 0: no step is known to be stable
  const Eigen::EigenSolver<StateMatrix> es(a, false);
  if (es.info() != Eigen::Success) return r;
  for (int i = 0; i < a.rows(); ++i)
    r.fastest_eigenvalue = std::max(r.fastest_eigenvalue, std::abs(es.eigenvalues()[i]));
  r.max_step = r.fastest_eigenvalue > 0 ? kRk4RealAxisLimit / r.fastest_eigenvalue
                                        : std::numeric_limits<double>::infinity();
  return r;
}

Rk4StabilityLimit rk4StabilityLimit(const Parameters& p, double speed) {
  return rk4StabilityLimit(stateMatrix(p, speed));
}

Rk4StabilityLimit rk4StabilityLimit(const NonlinearModel& m, double speed, const State& q,
                                    const SliderState& slider) {
  const auto rhs = [&](const State& x) {
    Derivatives d;
    return stateDerivative(m, x, appliedForces(m, speed, x, slider, d));
  };
  // Perturbations of about 1e-7 of each state's reference size (1 mm, 1 cm/s, 1 mrad, ...).
  static const double kRef[6] = {1e-3, 1e-2, 1e-3, 1e-2, 1e-3, 1e-2};
  StateMatrix j;
  for (int c = 0; c < 6; ++c) {
    const double e = 1e-7 * std::max(kRef[c], std::abs(q[c]));
    State up = q, down = q;
    up[c] += e;
    down[c] -= e;
    j.col(c) = (rhs(up) - rhs(down)) / (2 * e);
  }
  return rk4StabilityLimit(j);
}

}  // namespace rrw
