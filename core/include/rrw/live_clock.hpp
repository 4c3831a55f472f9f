// Real-time pacing for the live rig: the simulation thread asks the pacer how far simulated time
// should have got by now, given the wall clock and the slow-motion factor, and advances the model
// that far. The clock is injected so that tests can drive it by hand.
#pragma once

#include <chrono>

namespace rrw {

class LiveClock {
 public:
  virtual ~LiveClock() = default;
  virtual double seconds() const = 0;  // monotonic wall time, s
};

class SteadyLiveClock final : public LiveClock {
 public:
  double seconds() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

// A clock that moves only when told to (tests).
class ManualLiveClock final : public LiveClock {
 public:
  double seconds() const override { return now_; }
  void advance(double dt) { now_ += dt; }

 private:
  double now_ = 0;
};

inline constexpr double kMinSlowMotion = 0.05;
inline constexpr double kMaxSlowMotion = 1.0;

class LivePacer {
 public:
  // `max_lag`: simulated seconds the model may fall behind before the pacer gives the lag up
  // (resyncs) rather than racing to catch up (MuJoCo simulate's PhysicsLoop does the same).
  explicit LivePacer(double slow_motion = 1.0, double max_lag = 0.25);

  // Starts (or restarts after a pause) with simulated time `sim_now` at wall time `wall_now`.
  void start(double wall_now, double sim_now);
  // Clamped to [kMinSlowMotion, kMaxSlowMotion]; takes effect from `wall_now` on.
  void setSlowMotion(double factor, double wall_now);
  double slowMotion() const { return factor_; }

  // The simulated time the model should reach by `wall_now`, given it stands at `sim_now`. When it
  // is more than max_lag behind, the target is pulled in to sim_now + max_lag and the dropped time
  // counted in droppedTime().
  double target(double wall_now, double sim_now);
  double droppedTime() const { return dropped_; }

 private:
  double factor_;
  double max_lag_;
  double wall0_ = 0, sim0_ = 0;
  double dropped_ = 0;
};

}  // namespace rrw
