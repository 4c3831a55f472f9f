// What the user asks of the live rig (live_simulation.hpp), as values: set the roller speed
// target, bolt a different stiffness setup on, kick the truck, re-centre it. The UI never touches
// the simulation; it posts intents to an IntentQueue, and the simulation thread applies them at
// its next sync point, each exactly once and in the order posted (sequence numbers).
#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <variant>
#include <vector>

#include "rrw/parameters.hpp"

namespace rrw {

// The motor's new set point, m/s; the rollers ramp to it at the rig's acceleration (thesis 4.3:
// the speed was raised gradually), never in a step.
struct SetSpeedTarget {
  double speed = 0;
};

// New yaw/warp bars bolted on (thesis 4.4): new parameter values from the next sync point on; the
// truck's motion carries on from where it is.
struct ChangeSetup {
  std::string name;
  Parameters parameters;
};

enum class KickKind {
  Displacement,  // the truck pushed sideways by `size` (m) and let go, as by hand (4.3)
  Velocity,  // a lateral blow: `size` (m/s) added to the lateral velocity
};
struct Kick {
  KickKind kind = KickKind::Displacement;
  double size = 0;
};

// The truck put back centred and at rest (the experimenters let it centre itself, 4.3), and a
// derailment cleared.
struct Recentre {};

using IntentAction = std::variant<SetSpeedTarget, ChangeSetup, Kick, Recentre>;

struct Intent {
  std::uint64_t sequence = 0;  // 1, 2, 3, ... in posting order
  IntentAction action;
};

// Many producers (widgets, the guided demo), one consumer (the simulation thread). Holds the lock
// only to append or to swap the pending list out.
class IntentQueue {
 public:
  // Returns the intent's sequence number.
  std::uint64_t post(IntentAction action);
  // Everything posted since the last take, in order.
  std::vector<Intent> takeAll();
  std::uint64_t lastPosted() const;

 private:
  mutable std::mutex mutex_;
  std::vector<Intent> pending_;
  std::uint64_t next_ = 1;
};

}  // namespace rrw
