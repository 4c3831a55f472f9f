// How large a fixed RK4 step the models allow before the integration itself diverges: classical
// RK4 is stable for h * lambda inside its stability region, which reaches |h lambda| = 2.785 on
// the negative real axis (2.83 on the imaginary one). A step beyond 2.785 over the fastest
// eigenvalue's modulus grows that mode by round-off alone, whatever the physics.
#pragma once

#include "rrw/linear_model.hpp"
#include "rrw/nonlinear_model.hpp"
#include "rrw/state.hpp"

namespace rrw {

inline constexpr double kRk4RealAxisLimit = 2.785;

struct Rk4StabilityLimit {
  double fastest_eigenvalue = 0;  // its modulus, 1/s
  double max_step = 0;  // kRk4RealAxisLimit / fastest_eigenvalue, s (infinite: no dynamics)
};

// For a state matrix (the linear model's, or a Jacobian).
Rk4StabilityLimit rk4StabilityLimit(const StateMatrix& a);
// The linear model at `speed` (m/s).
Rk4StabilityLimit rk4StabilityLimit(const Parameters& p, double speed);
// The nonlinear model linearised at state `q` with the bearing stuck at `slider`'s anchor (its
// stiffest state), by central differences of the right-hand side: the creep damping (which goes
// as 1/speed) and the stuck bearing set the fastest modes.
Rk4StabilityLimit rk4StabilityLimit(const NonlinearModel& m, double speed, const State& q,
                                    const SliderState& slider);

}  // namespace rrw
