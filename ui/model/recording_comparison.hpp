// What the Recordings dock has chosen to compare, read at the moment it is needed: its tabs and
// tools ask the dock rather than keep copies that could go stale between its signals.
#pragma once

#include <functional>

#include "rrw/recording_data.hpp"

namespace rrw::ui {

struct ComparisonChoice {
  std::function<int()> recording;  // the selected recording's RecordingStore id, 0 for none
  std::function<int()> run;  // the compared run's RunStore id, 0 for none
  std::function<Channel()> channel;  // the channel chosen beside the run
};

}  // namespace rrw::ui
