#include "responsiveness_bench.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QSlider>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "main_window.hpp"
#include "locus_view.hpp"
#include "rrw/modal_analysis.hpp"
#include "rrw/units.hpp"
#include "run_controller.hpp"
#include "run_panel.hpp"
#include "run_store.hpp"
#include "whatif_panel.hpp"

namespace rrw::ui {

namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

// Ticks a 1 ms timer and records how late each tick is: the event loop's stall.
class StallProbe {
 public:
  StallProbe() {
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(1);
    QObject::connect(&timer_, &QTimer::timeout, [this] {
      const double now = static_cast<double>(clock_.nsecsElapsed()) / 1e6;
      stalls_.push_back(std::max(0.0, now - last_ - 1.0));
      if (now - last_ > 50 && qEnvironmentVariableIsSet("RRW_BENCH_TRACE"))
        std::printf("    stall of %.0f ms ending at %.0f ms\n", now - last_, now);
      last_ = now;
    });
  }
  void start() {
    clock_.start();
    last_ = 0;
    timer_.start();
  }
  void stop() { timer_.stop(); }
  const std::vector<double>& stalls() const { return stalls_; }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  double last_ = 0;
  std::vector<double> stalls_;
};

}  // namespace

int runResponsivenessBench(MainWindow& window, qint64 startupMs, const ResponsivenessGoals& goals) {
  // What-if latency: one slider step, the linear model re-solved over the speed range and the
  // root locus redrawn by the event-loop pass that follows, as a drag does it.
  QSlider* yaw = window.whatIfPanel()->slider("yaw_stiffness");
  std::vector<double> whatIf;
  QElapsedTimer t;
  for (int i = 0; i < 200; ++i) {
    t.start();
    yaw->setValue(200 + (i % 400));
    QCoreApplication::processEvents();
    whatIf.push_back(static_cast<double>(t.nsecsElapsed()) / 1e6);
  }

  // The linear analysis alone: one mode analysis, and the whole what-if re-solve.
  const Parameters& params = window.parameterSet().values;
  const double v = toSi(19.85, Dimension::Speed, UnitSystem::Imperial);
  t.start();
  for (int i = 0; i < 1000; ++i) analyseModes(params, v);
  const double oneAnalysisUs = static_cast<double>(t.nsecsElapsed()) / 1e3 / 1000;
  t.start();
  for (int i = 0; i < 20; ++i) computeLocusView(params, v, UnitSystem::Imperial);
  const double resolveMs = static_cast<double>(t.nsecsElapsed()) / 1e6 / 20;

  // The load: a 999 s run at a 1 ms step (just under the 1e6 samples a run may keep) streaming
  // as fast as the worker goes, while a slider is dragged at 60 Hz.
  RunPanel* panel = window.runPanel();
  panel->setDuration(999);
  panel->setPace(0);
  StallProbe probe;
  QTimer drag;
  drag.setInterval(16);
  int step = 0;
  QObject::connect(&drag, &QTimer::timeout, [&] { yaw->setValue(300 + (step++ % 300)); });
  QEventLoop loop;
  QObject::connect(&window, &MainWindow::runFinished, &loop, &QEventLoop::quit);
  QTimer::singleShot(30000, &loop, &QEventLoop::quit);
  probe.start();
  drag.start();
  QElapsedTimer runClock;
  runClock.start();
  QElapsedTimer submit;
  submit.start();
  const int id = window.startRun();
  if (qEnvironmentVariableIsSet("RRW_BENCH_TRACE"))
    std::printf("    submitting the run took %lld ms\n", static_cast<long long>(submit.elapsed()));
  if (id == 0) {
    std::fprintf(stderr, "the benchmark's run was rejected\n");
    return 2;
  }
  loop.exec();
  const double runMs = static_cast<double>(runClock.elapsed());
  drag.stop();
  probe.stop();
  const RunRecord* run = window.runStore().find(id);
  const double samples = run ? static_cast<double>(run->sampleCount) : 0;

  const auto& s = probe.stalls();
  const double p50 = percentile(s, 0.50), p99 = percentile(s, 0.99);
  const double worst = s.empty() ? 0 : *std::max_element(s.begin(), s.end());
  const bool ok = p99 < goals.p99StallMs && worst < goals.maxStallMs &&
                  static_cast<double>(startupMs) < goals.startupMs;
  std::printf("responsiveness (%s build)\n",
#ifdef NDEBUG
              "release"
#else
              "debug"
#endif
  );
  std::printf("  start-up to shown window   %6lld ms    (goal < %.0f ms)\n",
              static_cast<long long>(startupMs), goals.startupMs);
  std::printf("  load: %.0f samples streamed in %.0f ms (%.2f M samples/s), %d slider moves\n",
              samples, runMs, samples / runMs / 1e3, step);
  std::printf("  event-loop stall over %zu ticks: p50 %.2f ms, p99 %.2f ms (goal < %.0f), "
              "max %.2f ms (goal < %.0f)\n",
              s.size(), p50, p99, goals.p99StallMs, worst, goals.maxStallMs);
  std::printf("  what-if slider step (re-solve %d speeds + critical speed + redraw): "
              "p50 %.2f ms, max %.2f ms\n",
              kLocusSteps, percentile(whatIf, 0.5), *std::max_element(whatIf.begin(), whatIf.end()));
  std::printf("  linear analysis: %.1f us at one speed; what-if re-solve (locus + critical speed) "
              "%.2f ms\n",
              oneAnalysisUs, resolveMs);
  std::printf("  %s\n", ok ? "all goals met" : "GOALS MISSED");
  return ok ? 0 : 1;
}

}  // namespace rrw::ui
