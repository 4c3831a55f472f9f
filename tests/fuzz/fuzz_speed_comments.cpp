// libFuzzer target for the speed-comment parser (rrw::speedFromComments): the input's lines are
// the recording's '#' comments. It is called on the GUI thread, so nothing may throw at all; a
// speed it gives must be finite and positive.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "rrw/recording_speed.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> comments(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n')
      comments.emplace_back();
    else
      comments.back() += static_cast<char>(data[i]);
  }
  try {
    const rrw::CommentSpeed s = rrw::speedFromComments(comments);
    if (s.speed && !(std::isfinite(*s.speed) && *s.speed > 0)) std::abort();
    if (rrw::recordingSpeedFromComments(comments) != s.speed) std::abort();
  } catch (...) {
    std::abort();  // must not throw
  }
  return 0;
}
