#include "rrw/live_clock.hpp"

#include <algorithm>
#include <cmath>

namespace rrw {

namespace {
double clampFactor(double f) {
  return std::isfinite(f) ? std::clamp(f, kMinSlowMotion, kMaxSlowMotion) : kMaxSlowMotion;
}
}  // namespace

LivePacer::LivePacer(double slow_motion, double max_lag)
    : factor_(clampFactor(slow_motion)), max_lag_(max_lag) {}

void LivePacer::start(double wall_now, double sim_now) {
  wall0_ = wall_now;
  sim0_ = sim_now;
}

void LivePacer::setSlowMotion(double factor, double wall_now) {
  // Re-anchor at the current target so that the change applies from now, with no jump.
  sim0_ += (wall_now - wall0_) * factor_;
  wall0_ = wall_now;
  factor_ = clampFactor(factor);
}

double LivePacer::target(double wall_now, double sim_now) {
  double goal = sim0_ + (wall_now - wall0_) * factor_;
  if (goal - sim_now > max_lag_) {
    // Fallen behind (a slow machine, a debugger stop): give the lag up instead of racing.
    const double keep = sim_now + max_lag_;
    dropped_ += goal - keep;
    sim0_ -= goal - keep;
    goal = keep;
  }
  return goal;
}

}  // namespace rrw
