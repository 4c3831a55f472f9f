// Reading a time history at an arbitrary time, for playback and cursors.
#pragma once

#include "rrw/state.hpp"

namespace rrw {

// The state at time t, linearly interpolated between the samples around it and clamped to the
// first and last samples; zero for an empty history. Samples must be in increasing time.
State stateAt(const TimeHistory& h, double t);

// First and last sample times (0, 0 for an empty history).
double startTime(const TimeHistory& h);
double endTime(const TimeHistory& h);

}  // namespace rrw
