// The truck's state vector and time histories, shared by the linear and nonlinear models.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace rrw {

// q = (x_T, dx_T/dt, theta_T, dtheta_T/dt, theta_w, dtheta_w/dt), SI (m, m/s, rad, rad/s):
// thesis 3.5.2-3.5.7.
using State = Eigen::Matrix<double, 6, 1>;
enum StateIndex { kX = 0, kXDot = 1, kYaw = 2, kYawDot = 3, kWarp = 4, kWarpDot = 5 };

struct Sample {
  double t = 0;
  State q = State::Zero();
};
using TimeHistory = std::vector<Sample>;

// Receives each output sample as it is produced; returning false cancels the run.
using SampleSink = std::function<bool(const Sample&)>;

// The thesis's initial condition: a lateral displacement of -0.011 ft (5.2; LINMOD DATA Q).
State thesisInitialState();

}  // namespace rrw
