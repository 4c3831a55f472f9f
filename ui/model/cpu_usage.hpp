// CPU time of this process by thread group, and of the X server, read from /proc (Linux), for
// the frame-rate measurements: under Mesa's software renderer a frame's cost is spread over the
// GUI thread, llvmpipe's rasteriser threads and the X server, which copies each swapped frame.
#pragma once

#include <optional>
#include <string_view>

namespace rrw::ui {

struct CpuTimes {
  double mainMs = 0;  // the GUI thread (this process's first thread)
  double renderMs = 0;  // the 3D view's render thread (named rrw-render; osg_render_thread)
  double llvmpipeMs = 0;  // Mesa's rasteriser threads (named llvmpipe-N)
  double otherMs = 0;  // every other thread of this process (workers, Qt's event reader)
  std::optional<double> xServerMs;  // the X server of $DISPLAY, when it can be found
  double processMs() const { return mainMs + renderMs + llvmpipeMs + otherMs; }
};

CpuTimes readCpuTimes();
// Later minus earlier, field by field.
CpuTimes operator-(const CpuTimes& later, const CpuTimes& earlier);

// User plus system time in clock ticks from the text of a /proc/<pid>/stat file (fields 14
// and 15, counted after the parenthesised command name, which may itself hold spaces and
// parentheses); nothing if the text is not such a line.
std::optional<long long> statTicks(std::string_view statLine);

}  // namespace rrw::ui
