// Records the frames a 3D view puts on screen over a measuring window, for the frame-rate
// measurements (`rollerrig --measure-fps`, `rollerrig-view3d --measure-fps`): how many, the time
// between one and the next (what a viewer sees as smoothness), how long each took from its paint
// to its buffer swap, and the CPU time spent meanwhile by thread group and by the X server.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <span>
#include <vector>

#include "model/cpu_usage.hpp"

namespace rrw::ui {

class OsgWidget;

struct Spread {
  double p50 = 0, p99 = 0, max = 0;
};
// Nearest-rank percentiles and the maximum of `values` (all zero when empty).
Spread spreadOf(std::span<const double> values);

struct FrameFigures {
  std::size_t frames = 0;
  double seconds = 0;
  Spread interval;  // ms from one swap to the next
  Spread draw;  // ms from a frame's paint to its swap
  CpuTimes cpu;  // over the window
  double framesPerSecond() const { return seconds > 0 ? static_cast<double>(frames) / seconds : 0; }
};

// Two lines (frames and timings; CPU per frame), each starting with `indent`.
QString describe(const FrameFigures& f, const QString& indent);

class FrameRecorder : public QObject {
  Q_OBJECT

 public:
  explicit FrameRecorder(OsgWidget& view, QObject* parent = nullptr);
  // Starts a window (dropping any earlier one); frames swapped from now on count.
  void start();
  FrameFigures stop();

 private:
  OsgWidget& view_;
  bool trace_ = false;
  bool running_ = false;
  QElapsedTimer clock_;
  double lastSwapMs_ = -1;
  std::vector<double> intervals_, draws_;
  CpuTimes cpu0_;
};

}  // namespace rrw::ui
