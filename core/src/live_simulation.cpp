#include "rrw/live_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "rrw/modal_analysis.hpp"
#include "rrw/nonlinear_forces.hpp"

namespace rrw {
namespace {

constexpr std::size_t kAppliedLogSize = 256;

std::string speedText(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v / kMetresPerFoot << " ft/s";
  return o.str();
}

}  // namespace

LiveSimulation::LiveSimulation(std::string setup_name, const Parameters& p, LiveSettings s)
    : setup_(std::move(setup_name)), s_(s) {
  if (!(std::isfinite(s_.sample_interval) && s_.sample_interval > 0))
    throw InputError("live rig: sample interval must be a finite number of seconds > 0");
  if (!(std::isfinite(s_.acceleration) && s_.acceleration > 0))
    throw InputError("live rig: motor acceleration must be finite and > 0");
  if (!(s_.min_speed > 0 && s_.max_speed >= s_.min_speed))
    throw InputError("live rig: need 0 < minimum speed <= maximum speed");
  rebuild(p);
  speed_ = target_ = std::clamp(s_.initial_speed, s_.min_speed, s_.max_speed);
  slider_ = SliderState{q_[kWarp]};
  history_.push_back({t_, q_, speed_, false});
}

void LiveSimulation::rebuild(const Parameters& p) {
  // Check and build first, then swap: a setup that fails leaves the running one in place.
  if (const auto issues = validate(p); !issues.empty()) throw InputError(issues.front().message);
  NonlinearSetup next = makeNonlinearSetup(p, s_.options, s_.geometry);
  double freq = 0;
  critical_ = criticalSpeedOf(p, &freq);
  critical_frequency_ = critical_ ? std::optional<double>(freq) : std::nullopt;
  model_ = std::move(next);
  p_ = p;
}

std::optional<double> LiveSimulation::criticalSpeedOf(const Parameters& p, double* frequency) {
  const CriticalSpeed c = linearCriticalSpeed(p, 1.0 * kMetresPerFoot, 100.0 * kMetresPerFoot, 100);
  if (frequency && c.frequency) *frequency = *c.frequency;
  return c.speed;
}

void LiveSimulation::enqueue(const Intent& intent) {
  // Already applied, or already waiting: never twice.
  if (intent.sequence <= last_applied_) return;
  for (const Intent& p : pending_)
    if (p.sequence == intent.sequence) return;
  pending_.push_back(intent);
}

void LiveSimulation::enqueue(const std::vector<Intent>& intents) {
  for (const Intent& i : intents) enqueue(i);
}

void LiveSimulation::apply(const Intent& intent) {
  std::string what;
  std::visit(
      [&](const auto& a) {
        using T = std::decay_t<decltype(a)>;
        if constexpr (std::is_same_v<T, SetSpeedTarget>) {
          if (!std::isfinite(a.speed)) {
            what = "speed target ignored: not a finite number";
            return;
          }
          target_ = std::clamp(a.speed, s_.min_speed, s_.max_speed);
          what = "speed target " + speedText(target_);
        } else if constexpr (std::is_same_v<T, ChangeSetup>) {
          try {
            rebuild(a.parameters);
            setup_ = a.name;
            what = "setup " + a.name;
          } catch (const std::exception& e) {
            what = "setup " + a.name + " rejected: " + e.what();
            message_ = what;
          }
        } else if constexpr (std::is_same_v<T, Kick>) {
          if (!std::isfinite(a.size) || derailed_) {
            what = derailed_ ? "kick ignored: derailed (re-centre first)" : "kick ignored: size";
            return;
          }
          if (a.kind == KickKind::Displacement) {
            q_[kX] += a.size;
            what = "kick: displacement " + std::to_string(a.size * 1e3) + " mm";
          } else {
            q_[kXDot] += a.size;
            what = "kick: velocity " + std::to_string(a.size * 1e3) + " mm/s";
          }
          // A push past the geometry's range is held at its edge (the hand meets the flange).
          const double edge = 0.98 * model_.geometry->maxLateral();
          const WheelsetPositions y = wheelsetPositions(p_, q_);
          const double worst = std::max(std::abs(y.front), std::abs(y.rear));
          if (worst > edge) q_[kX] -= std::copysign(worst - edge, q_[kX]);
        } else {
          q_ = State::Zero();
          slider_ = SliderState{0.0};
          derailed_ = false;
          message_.clear();
          // A new observation: what happened before the truck was put back is not its motion.
          observe_from_ = t_ + 0.5 * s_.sample_interval;  // after the last sample before it
          what = "re-centred";
        }
      },
      intent.action);
  last_applied_ = intent.sequence;
  ++applied_count_;
  applied_.push_back({intent.sequence, t_, std::move(what)});
  if (applied_.size() > kAppliedLogSize) applied_.erase(applied_.begin());
}

bool LiveSimulation::flangeAt(const State& q) const {
  const WheelsetPositions y = wheelsetPositions(p_, q);
  const double limit = model_.geometry->flangeContactAngle();
  for (double w : {y.front, y.rear}) {
    const GeometrySample g = model_.geometry->at(w);
    if (g.status != GeometryStatus::Ok) return true;
    if (g.contact.left.contact_angle >= limit || g.contact.right.contact_angle >= limit)
      return true;
  }
  return false;
}

void LiveSimulation::step() {
  const double h = s_.sample_interval;
  // The motor: towards the target at the rig's acceleration, constant over the interval.
  const double dv = std::clamp(target_ - speed_, -s_.acceleration * h, s_.acceleration * h);
  speed_ += dv;
  bool flange = false;
  if (!derailed_) {
    NonlinearRunSettings rs;
    rs.speed = speed_;
    rs.duration = h;
    rs.initial = q_;
    rs.initial_slider = slider_;
    rs.integrator = s_.options.listing_mode ? IntegratorKind::Rk4 : IntegratorKind::DormandPrince;
    rs.rtol = s_.rtol;
    rs.output_interval = 0;  // only the end state is needed
    const NonlinearRunResult r =
        runNonlinear(*model_.model, rs, SampleSink([](const Sample&) { return true; }));
    if (r.status == RunStatus::Completed) {
      q_ = r.final_state;
      slider_ = r.final_slider;
      flange = r.flange_contact_onsets > 0 || flangeAt(q_);
    } else {
      q_ = r.final_state.allFinite() ? r.final_state : q_;
      derailed_ = true;
      flange = true;
      message_ =
          r.status == RunStatus::FlangeClimbDerailment
              ? "derailed at " + speedText(speed_) + ": a wheelset climbed off the rollers"
              : "the model stopped (" + std::string(runStatusName(r.status)) + "): " + r.message;
    }
  } else {
    flange = true;
  }
  t_ += h;
  history_.push_back({t_, q_, speed_, flange});
  while (!history_.empty() && history_.front().t < t_ - s_.history) history_.pop_front();
}

void LiveSimulation::advance(double dt) {
  // The sync point: intents in sequence order, each once.
  std::stable_sort(pending_.begin(), pending_.end(),
                   [](const Intent& a, const Intent& b) { return a.sequence < b.sequence; });
  for (const Intent& i : pending_)
    if (i.sequence > last_applied_) apply(i);
  pending_.clear();
  if (!(std::isfinite(dt) && dt > 0)) return;
  carry_ += dt;
  const double h = s_.sample_interval;
  const auto n = static_cast<long long>(std::floor(carry_ / h + 1e-9));
  for (long long k = 0; k < n; ++k) step();
  carry_ -= static_cast<double>(n) * h;
  if (carry_ < 0) carry_ = 0;
}

std::vector<LiveSample> LiveSimulation::samplesAfter(double after) const {
  auto it = std::upper_bound(history_.begin(), history_.end(), after,
                             [](double a, const LiveSample& s) { return a < s.t; });
  return {it, history_.end()};
}

LiveClassification LiveSimulation::classify() const {
  if (derailed_) {
    LiveClassification c;
    c.cls = LiveClass::Derailed;
    return c;
  }
  // The last window of history is all the classifier reads.
  const double from = std::max(t_ - s_.classifier.window - s_.sample_interval, observe_from_);
  const auto first = std::lower_bound(history_.begin(), history_.end(), from,
                                      [](const LiveSample& s, double v) { return s.t < v; });
  const auto n = static_cast<std::size_t>(history_.end() - first);
  std::vector<double> t(n), x(n);
  // Not std::vector<bool>: a span needs contiguous bools.
  auto flags = std::make_unique<bool[]>(n);
  std::size_t i = 0;
  for (auto it = first; it != history_.end(); ++it, ++i) {
    t[i] = it->t;
    x[i] = it->q[kX];
    flags[i] = it->flange;
  }
  return classifyLiveWindow(t, x, std::span<const bool>(flags.get(), n), s_.classifier);
}

LiveStatus LiveSimulation::status() const {
  LiveStatus st;
  st.t = t_;
  st.speed = speed_;
  st.speed_target = target_;
  st.setup = setup_;
  st.motion = classify();
  st.linear_critical_speed = critical_;
  st.linear_critical_frequency = critical_frequency_;
  st.last_applied = last_applied_;
  st.applied_count = applied_count_;
  st.message = message_;
  return st;
}

}  // namespace rrw
