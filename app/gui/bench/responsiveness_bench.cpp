#include "bench/responsiveness_bench.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QSlider>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "model/locus_view.hpp"
#include "model/run_controller.hpp"
#include "model/run_store.hpp"
#include "parameters/whatif_panel.hpp"
#include "plot/root_locus_plot.hpp"
#include "plot/time_history_plot.hpp"
#include "plot/wheel_history_plot.hpp"
#include "rrw/modal_analysis.hpp"
#include "rrw/units.hpp"
#include "runs/run_panel.hpp"
#include "shell/main_window.hpp"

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
      times_.push_back(now);
      if (now - last_ > 30 && qEnvironmentVariableIsSet("RRW_BENCH_TRACE"))
        std::printf("    stall of %.0f ms ending at %.0f ms%s\n", now - last_, now,
                    context_ ? context_().c_str() : "");
      last_ = now;
    });
  }
  void start() {
    clock_.start();
    last_ = 0;
    timer_.start();
  }
  void stop() { timer_.stop(); }
  // What the trace prints beside each long stall (the plots' last redraw times).
  void setContext(std::function<std::string()> context) { context_ = std::move(context); }
  const std::vector<double>& stalls() const { return stalls_; }
  double now() const { return static_cast<double>(clock_.nsecsElapsed()) / 1e6; }
  // The stalls of the ticks that ended in [from, to) ms after start().
  std::vector<double> between(double from, double to) const {
    std::vector<double> out;
    for (std::size_t i = 0; i < stalls_.size(); ++i)
      if (times_[i] >= from && times_[i] < to) out.push_back(stalls_[i]);
    return out;
  }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  std::function<std::string()> context_;
  double last_ = 0;
  std::vector<double> stalls_;
  std::vector<double> times_;
};

struct StallFigures {
  std::size_t ticks = 0;
  double p50 = 0, p99 = 0, max = 0;
};
StallFigures figures(const std::vector<double>& s) {
  if (s.empty()) return {};
  return {s.size(), percentile(s, 0.50), percentile(s, 0.99),
          *std::max_element(s.begin(), s.end())};
}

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

  // The load, two runs queued back to back while a slider is dragged at 60 Hz:
  //  1. a nonlinear run with per-wheel diagnostics at the thesis's 19.85 ft/s (Figure 15; above
  //     the critical speed the cone's run soon leaves the geometry and stops), paced at real
  //     time for 12 s, so all nine truck and wheel panels grow live for as long as a class
  //     would watch one;
  //  2. a linear 999 s run at a 1 ms step (just under the 1e6 samples a run may keep) streaming
  //     as fast as the worker goes.
  constexpr double kNonlinearSeconds = 12;
  RunPanel* panel = window.runPanel();
  panel->setModel(ModelKind::Nonlinear);
  panel->setWheelDiagnostics(true);
  panel->setSpeed(toSi(19.85, Dimension::Speed, UnitSystem::Imperial));
  panel->setDuration(kNonlinearSeconds);
  panel->setPace(1.0);
  StallProbe probe;
  probe.setContext([&window] {
    char text[160];
    std::snprintf(text, sizeof text, "; last redraws: truck %.1f, wheels %.1f, locus %.1f ms",
                  window.timeHistoryPlot()->lastReplotMs(),
                  window.wheelHistoryPlot()->lastReplotMs(),
                  window.rootLocusPlot()->lastReplotMs());
    return std::string(text);
  });
  QTimer drag;
  drag.setInterval(16);
  int step = 0;
  QObject::connect(&drag, &QTimer::timeout, [&] { yaw->setValue(300 + (step++ % 300)); });
  QEventLoop loop;
  int finishedRuns = 0;
  double firstEndMs = 0;
  QObject::connect(&window, &MainWindow::runFinished, &loop, [&] {
    if (++finishedRuns == 1) firstEndMs = probe.now();
    if (finishedRuns == 2) loop.quit();
  });
  QTimer::singleShot(90000, &loop, &QEventLoop::quit);
  probe.start();
  drag.start();
  QElapsedTimer submit;
  submit.start();
  const int nonlinearId = window.startRun();
  panel->setModel(ModelKind::Linear);
  panel->setDuration(999);
  panel->setPace(0);
  const int linearId = window.startRun();
  if (qEnvironmentVariableIsSet("RRW_BENCH_TRACE"))
    std::printf("    submitting the runs took %lld ms\n", static_cast<long long>(submit.elapsed()));
  if (nonlinearId == 0 || linearId == 0) {
    std::fprintf(stderr, "the benchmark's runs were rejected\n");
    return 2;
  }
  loop.exec();
  const double endMs = probe.now();
  drag.stop();
  probe.stop();
  const RunRecord* nl = window.runStore().find(nonlinearId);
  const RunRecord* lin = window.runStore().find(linearId);
  const double nlSamples = nl ? static_cast<double>(nl->sampleCount) : 0;
  const double nlWheelSamples = nl ? static_cast<double>(nl->wheelSampleCount) : 0;
  const double linSamples = lin ? static_cast<double>(lin->sampleCount) : 0;

  const auto& s = probe.stalls();
  const StallFigures all = figures(s);
  const StallFigures nlPhase = figures(probe.between(0, firstEndMs));
  const StallFigures linPhase = figures(probe.between(firstEndMs, endMs + 1));
  const bool ok = all.p99 < goals.p99StallMs && all.max < goals.maxStallMs &&
                  static_cast<double>(startupMs) < goals.startupMs;
  std::printf("responsiveness (%s build)\n",
#ifdef NDEBUG
              "release"
#else
              "debug"
#endif
  );
  // The machine's load while measuring: on a shared machine it explains much of the stall.
  if (QFile f(QStringLiteral("/proc/loadavg")); f.open(QIODevice::ReadOnly))
    std::printf("  load average (1, 5, 15 min) at the end: %s\n",
                f.readLine().split(' ').mid(0, 3).join(' ').constData());
  std::printf("  start-up to shown window   %6lld ms    (goal < %.0f ms)\n",
              static_cast<long long>(startupMs), goals.startupMs);
  std::printf(
      "  load 1: nonlinear 19.85 ft/s, real time, %.0f samples + %.0f wheel samples in "
      "%.0f ms wall\n",
      nlSamples, nlWheelSamples, firstEndMs);
  std::printf("  load 2: linear, as fast as possible, %.0f samples in %.0f ms (%.2f M samples/s)\n",
              linSamples, endMs - firstEndMs, linSamples / std::max(1.0, endMs - firstEndMs) / 1e3);
  std::printf("  %d slider moves at 60 Hz throughout; wheel panels' redraw %.2f ms (average)\n",
              step, window.wheelHistoryPlot()->averageReplotMs());
  auto line = [&](const char* what, const StallFigures& f) {
    std::printf("  stall %-22s over %6zu ticks: p50 %.2f ms, p99 %.2f ms, max %.2f ms\n", what,
                f.ticks, f.p50, f.p99, f.max);
  };
  line("(nonlinear, paced)", nlPhase);
  line("(linear, unpaced)", linPhase);
  line("(whole load)", all);
  std::printf("  goals: p99 < %.0f ms, max < %.0f ms\n", goals.p99StallMs, goals.maxStallMs);
  std::printf(
      "  what-if slider step (re-solve %d speeds + critical speed + redraw): "
      "p50 %.2f ms, max %.2f ms\n",
      kLocusSteps, percentile(whatIf, 0.5), *std::max_element(whatIf.begin(), whatIf.end()));
  std::printf(
      "  linear analysis: %.1f us at one speed; what-if re-solve (locus + critical speed) "
      "%.2f ms\n",
      oneAnalysisUs, resolveMs);
  std::printf("  %s\n", ok ? "all goals met" : "GOALS MISSED");
  return ok ? 0 : 1;
}

}  // namespace rrw::ui
