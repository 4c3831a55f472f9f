// The rig speed a recording was made at, when its header says it. The fitted damping ratio and
// natural frequency belong on the speed plots (thesis Table 2) at that speed; the example files
// (recording_synth.hpp) write "speed 14.18 ft/s (4.322 m/s)" in a '#' comment.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rrw {

struct CommentSpeed {
  std::optional<double> speed;  // m/s
  // Why a "speed <number> <unit>" comment was not taken (a number out of range, not finite or
  // not positive), naming the comment; empty when none was refused.
  std::string problem;
};

// The first "speed <number> <unit>" in the comment lines (any case; an optional '=' or ':'
// after "speed"; units ft/s, fps, m/s, km/h, mph), in m/s. A linear scan of each line (no
// regex, no recursion): any line length is safe, and nothing throws.
CommentSpeed speedFromComments(const std::vector<std::string>& comments);

// The speed alone: nothing when no comment gives a finite, positive one.
std::optional<double> recordingSpeedFromComments(const std::vector<std::string>& comments);

}  // namespace rrw
