// The live rig: the nonlinear model (nonlinear_model.hpp) running open-ended, driven like the
// Virginia Tech roller rig (thesis 4.3). A value owned by one thread: advance(dt) first applies
// the intents posted since the last call (the sync point), each exactly once in sequence order,
// then integrates dt of simulated time in steps of `sample_interval`, ramping the roller speed at
// the motor's acceleration, and keeps a bounded history for the plots, the 3D view and the
// classification. No Qt; deterministic for a given sequence of intents and advance() calls.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "rrw/live_classification.hpp"
#include "rrw/live_intents.hpp"
#include "rrw/nonlinear_setup.hpp"
#include "rrw/nonlinear_simulation.hpp"

namespace rrw {

struct LiveSettings {
  double sample_interval =
      5e-3;  // s: history resolution; the speed ramp is piecewise constant on it
  double history = 20.0;  // s of history kept (bounded)
  // Motor ramp, m/s^2: 2 ft/s per second, so 20 -> 40 ft/s takes 10 s, as "gradually" (4.3).
  double acceleration = 2.0 * kMetresPerFoot;
  double min_speed = 2.0 * kMetresPerFoot;  // the creepages go as 1/V: keep V away from 0
  double max_speed = 60.0 * kMetresPerFoot;  // above every setup's hunting speed (Table 4/8)
  double initial_speed = 10.0 * kMetresPerFoot;
  // The contact table (Appendix C): real flange contact, and hunting that stays on the rollers.
  GeometryChoice geometry{GeometryKind::ContactTable};
  NonlinearOptions options{};
  double rtol = 1e-7;
  LiveClassifierSettings classifier{};
};

struct LiveSample {
  double t = 0;  // simulated s since the rig was built
  State q = State::Zero();
  double speed = 0;  // m/s, roller surface speed
  bool flange = false;
};

// One intent as it was applied, for the record (tests, the UI's log).
struct AppliedIntent {
  std::uint64_t sequence = 0;
  double t = 0;  // simulated time of the sync point
  std::string what;
};

struct LiveStatus {
  double t = 0;
  double speed = 0, speed_target = 0;  // m/s
  std::string setup;
  LiveClassification motion;
  std::optional<double> linear_critical_speed;  // m/s, of the current setup
  std::optional<double> linear_critical_frequency;  // rad/s
  std::uint64_t last_applied = 0;  // sequence number of the last intent applied
  std::uint64_t applied_count = 0;
  std::string message;  // why the rig stopped (derailment, a model error), for people
};

class LiveSimulation {
 public:
  // Throws InputError when the parameters or the geometry source are not usable.
  LiveSimulation(std::string setup_name, const Parameters& p, LiveSettings s = {});

  // For the owning thread: queue intents to apply at the next sync point, where they are applied
  // in sequence order. One whose sequence is already waiting, or is not above the last one applied,
  // is ignored (never applied twice).
  void enqueue(const Intent& intent);
  void enqueue(const std::vector<Intent>& intents);

  // The sync point, then `dt` (s, >= 0) of simulated time. Time left below one sample interval
  // is carried to the next call, so many small calls advance exactly as one large one.
  void advance(double dt);

  double time() const { return t_; }
  const State& state() const { return q_; }
  double speed() const { return speed_; }
  double speedTarget() const { return target_; }
  const std::string& setupName() const { return setup_; }
  const Parameters& parameters() const { return p_; }
  const LiveSettings& settings() const { return s_; }
  bool derailed() const { return derailed_; }

  const std::deque<LiveSample>& history() const { return history_; }
  // Samples with t > `after`, in order (what a consumer has not seen yet).
  std::vector<LiveSample> samplesAfter(double after) const;
  LiveClassification classify() const;
  LiveStatus status() const;
  const std::vector<AppliedIntent>& appliedLog() const { return applied_; }  // last 256

  // The linear model's critical speed (modal_analysis.hpp) of a parameter set, searched over
  // 1-100 ft/s; empty if none.
  static std::optional<double> criticalSpeedOf(const Parameters& p, double* frequency = nullptr);

 private:
  void apply(const Intent& intent);
  void step();  // one sample interval
  void rebuild(const Parameters& p);
  bool flangeAt(const State& q) const;

  std::string setup_;
  Parameters p_;
  LiveSettings s_;
  NonlinearSetup model_;
  double t_ = 0, carry_ = 0;
  double observe_from_ = 0;  // the classification looks no further back (the last re-centre)
  State q_ = State::Zero();
  SliderState slider_{};
  double speed_ = 0, target_ = 0;
  bool derailed_ = false;
  std::string message_;
  std::optional<double> critical_, critical_frequency_;
  std::deque<LiveSample> history_;
  std::vector<Intent> pending_;
  std::uint64_t last_applied_ = 0, applied_count_ = 0;
  std::vector<AppliedIntent> applied_;
};

}  // namespace rrw
