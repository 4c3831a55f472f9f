#include "view3d/frame_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "view3d/osg_widget.hpp"

namespace rrw::ui {

Spread spreadOf(std::span<const double> values) {
  if (values.empty()) return {};
  std::vector<double> v(values.begin(), values.end());
  std::sort(v.begin(), v.end());
  // Nearest rank: the smallest value with at least p of the values at or below it.
  auto rank = [&v](double p) {
    const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
    return v[std::clamp<std::size_t>(k, 1, v.size()) - 1];
  };
  return {rank(0.50), rank(0.99), v.back()};
}

QString describe(const FrameFigures& f, const QString& indent) {
  const double n = std::max<double>(1.0, static_cast<double>(f.frames));
  QString cpu = QStringLiteral(
                    "%1CPU per frame: %2 ms in this process (GUI thread %3, render "
                    "thread %4, llvmpipe threads %5, other threads %6)")
                    .arg(indent)
                    .arg(f.cpu.processMs() / n, 0, 'f', 1)
                    .arg(f.cpu.mainMs / n, 0, 'f', 1)
                    .arg(f.cpu.renderMs / n, 0, 'f', 1)
                    .arg(f.cpu.llvmpipeMs / n, 0, 'f', 1)
                    .arg(f.cpu.otherMs / n, 0, 'f', 1);
  if (f.cpu.xServerMs)
    cpu += QStringLiteral(", X server %1 ms").arg(*f.cpu.xServerMs / n, 0, 'f', 1);
  return QStringLiteral(
             "%1%2 frames/s (%3 frames in %4 s); frame interval p50 %5, p99 %6, max "
             "%7 ms; paint to swap p50 %8, p99 %9, max %10 ms\n%11")
      .arg(indent)
      .arg(f.framesPerSecond(), 0, 'f', 1)
      .arg(f.frames)
      .arg(f.seconds, 0, 'f', 1)
      .arg(f.interval.p50, 0, 'f', 1)
      .arg(f.interval.p99, 0, 'f', 1)
      .arg(f.interval.max, 0, 'f', 1)
      .arg(f.draw.p50, 0, 'f', 1)
      .arg(f.draw.p99, 0, 'f', 1)
      .arg(f.draw.max, 0, 'f', 1)
      .arg(cpu);
}

FrameRecorder::FrameRecorder(OsgWidget& view, QObject* parent)
    : QObject(parent), view_(view), trace_(qEnvironmentVariableIntValue("RRW_BENCH_TRACE") != 0) {
  connect(&view_, &OsgWidget::frameSwapped, this, [this] {
    if (!running_) return;
    const double now = static_cast<double>(clock_.nsecsElapsed()) / 1e6;
    if (lastSwapMs_ >= 0) {
      intervals_.push_back(now - lastSwapMs_);
      // RRW_BENCH_TRACE=1: each frame that came late, to find what delays it.
      if (trace_ && now - lastSwapMs_ > 25)
        std::fprintf(stderr,
                     "    late frame: %.1f ms after the last, at %.0f ms, drawn in %.1f ms\n",
                     now - lastSwapMs_, now, view_.lastFrameMs());
    }
    lastSwapMs_ = now;
    draws_.push_back(view_.lastFrameMs());
  });
}

void FrameRecorder::start() {
  intervals_.clear();
  draws_.clear();
  lastSwapMs_ = -1;
  cpu0_ = readCpuTimes();
  clock_.start();
  running_ = true;
}

FrameFigures FrameRecorder::stop() {
  running_ = false;
  FrameFigures f;
  f.seconds = static_cast<double>(clock_.nsecsElapsed()) / 1e9;
  f.cpu = readCpuTimes() - cpu0_;
  f.frames = draws_.size();
  f.interval = spreadOf(intervals_);
  f.draw = spreadOf(draws_);
  return f;
}

}  // namespace rrw::ui
