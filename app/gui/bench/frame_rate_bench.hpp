// `rollerrig --measure-fps S`: the 3D view's frame rate in the workbench window while the plots
// update, in two phases of S seconds each:
//   1. playback: a 20 s linear run at 19.85 ft/s (computed first) plays in the 3D view, and the
//      time-history plots' cursor follows every frame;
//   2. streaming: a nonlinear run with its wheel panels is computed in real time, the plots grow
//      on every drain and the 3D view follows the newest sample.
// For each it prints the frames per second, the frame interval and paint-to-swap times (p50,
// p99, max) and the CPU time per frame by thread group and of the X server (the machine's load
// changes frames per second much more than CPU per frame).
#pragma once

#include <QSize>
#include <optional>

namespace rrw::ui {

class MainWindow;
class TruckView;

struct FrameRateBenchOptions {
  double seconds = 10;  // per phase
  std::optional<QSize> viewSize;  // the 3D area floated to this size; else the docked layout
  double goalFps = 60;
};

// Prints the figures to stdout; returns 0 when the playback phase reached the goal, 1 when it
// did not, 2 when the runs could not be made.
int runFrameRateBench(MainWindow& window, TruckView& view, const FrameRateBenchOptions& options);

}  // namespace rrw::ui
