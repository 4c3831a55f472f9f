// The rig speed a recording was made at, when its header says it. The fitted damping ratio and
// natural frequency belong on the speed plots (thesis Table 2) at that speed; the example files
// (recording_synth.hpp) write "speed 14.18 ft/s (4.322 m/s)" in a '#' comment.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rrw {

// The first "speed <number> <unit>" in the comment lines (any case; an optional '=' or ':'
// after "speed"; units ft/s, fps, m/s, km/h, mph), in m/s. Nothing when no comment says it or
// the number is not finite and positive.
std::optional<double> recordingSpeedFromComments(const std::vector<std::string>& comments);

}  // namespace rrw
