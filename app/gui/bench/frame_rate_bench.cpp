#include "bench/frame_rate_bench.hpp"

#include <QApplication>
#include <QDockWidget>
#include <QEventLoop>
#include <QFile>
#include <QScreen>
#include <QTimer>
#include <cstdio>

#include "rrw/units.hpp"
#include "runs/run_panel.hpp"
#include "shell/main_window.hpp"
#include "view3d/frame_recorder.hpp"
#include "view3d/osg_widget.hpp"
#include "view3d/truck_view.hpp"

namespace rrw::ui {
namespace {

constexpr double kThesisSpeedFtS = 19.85;  // Figure 15's run
constexpr double kPlaybackRunS = 20;
constexpr int kWarmUpMs = 1000;  // first frames pay for uploads and font caches

void waitMs(int ms) {
  QEventLoop loop;
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  loop.exec();
}

// Waits for run `id` to finish, at most `timeoutMs`; false on a timeout.
bool waitForRun(MainWindow& window, int id, int timeoutMs) {
  QEventLoop loop;
  bool done = false;
  const auto c = QObject::connect(&window, &MainWindow::runFinished, &loop, [&](int finished) {
    if (finished != id) return;
    done = true;
    loop.quit();
  });
  QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
  loop.exec();
  QObject::disconnect(c);
  return done;
}

QString loadAverage() {
  QFile f(QStringLiteral("/proc/loadavg"));
  if (!f.open(QIODevice::ReadOnly)) return QStringLiteral("?");
  return QString::fromLatin1(f.readLine().split(' ').mid(0, 3).join(' '));
}

void print(const QString& s) {
  std::printf("%s\n", qPrintable(s));
  std::fflush(stdout);
}

// Floats the view's dock and sizes it so the 3D area is `size`, beside the main window when the
// screen has the room.
void floatView(MainWindow& window, TruckView& view, QSize size) {
  auto* dock = qobject_cast<QDockWidget*>(view.parentWidget());
  if (!dock) return;
  dock->setFloating(true);
  view.osgWidget()->setFixedSize(size);
  dock->adjustSize();
  const QRect screen = window.screen()->availableGeometry();
  const int x = window.frameGeometry().right() + 1;
  dock->move(x + dock->width() <= screen.right() + 1 ? x : screen.left(), screen.top());
  dock->show();
}

}  // namespace

int runFrameRateBench(MainWindow& window, TruckView& view, const FrameRateBenchOptions& o) {
  OsgWidget* gl = view.osgWidget();
  if (auto* dock = qobject_cast<QDockWidget*>(view.parentWidget())) dock->raise();
  if (o.viewSize) floatView(window, view, *o.viewSize);
  waitMs(300);  // laid out and exposed

  const QSurfaceFormat f = gl->actualFormat();
  const double dpr = gl->devicePixelRatioF();
  print(QStringLiteral("3D view frame rate in the workbench (%1 build): 3D area %2x%3 px (%4), "
                       "window %5x%6, GL %7.%8 with %9 samples, depth %10")
            .arg(
#ifdef NDEBUG
                QStringLiteral("release")
#else
                QStringLiteral("debug")
#endif
                    )
            .arg(qRound(gl->width() * dpr))
            .arg(qRound(gl->height() * dpr))
            .arg(QLatin1String(backendName(gl->backend())))
            .arg(window.width())
            .arg(window.height())
            .arg(f.majorVersion())
            .arg(f.minorVersion())
            .arg(std::max(0, f.samples()))
            .arg(f.depthBufferSize()));
  print(QStringLiteral("  load average (1, 5, 15 min) at the start: %1").arg(loadAverage()));

  FrameRecorder recorder(*gl);
  const int measureMs = static_cast<int>(o.seconds * 1000);

  // 1. Playback of a stored run, the plots' cursor following.
  RunPanel* panel = window.runPanel();
  panel->setModel(ModelKind::Linear);
  panel->setSpeed(kThesisSpeedFtS * kMetresPerFoot);
  panel->setDuration(kPlaybackRunS);
  panel->setPace(0);
  const int linear = window.startRun();
  if (linear == 0 || !waitForRun(window, linear, 120000)) {
    std::fprintf(stderr, "rollerrig: the measurement's linear run did not finish\n");
    return 2;
  }
  emit window.currentRunChanged(linear);
  view.setLooping(true);
  view.setPlaybackRate(1.0);
  view.setTime(0);
  view.play();
  waitMs(kWarmUpMs);
  recorder.start();
  waitMs(measureMs);
  const FrameFigures playback = recorder.stop();
  view.pause();
  print(QStringLiteral("  playback (20 s linear run at %1 ft/s, the plots' cursor following):")
            .arg(kThesisSpeedFtS));
  print(describe(playback, QStringLiteral("    ")));

  // 2. A run being computed: plots growing, the view following its newest sample.
  panel->setModel(ModelKind::Nonlinear);
  panel->setWheelDiagnostics(true);
  panel->setDuration(o.seconds + 2.0 * kWarmUpMs / 1000);
  panel->setPace(1.0);
  const int nonlinear = window.startRun();
  if (nonlinear == 0) {
    std::fprintf(stderr, "rollerrig: the measurement's nonlinear run was rejected\n");
    return 2;
  }
  bool ended = false;
  const auto c =
      QObject::connect(&window, &MainWindow::runFinished, gl,
                       [&ended, nonlinear](int id) { ended = ended || id == nonlinear; });
  waitMs(kWarmUpMs);
  recorder.start();
  QEventLoop loop;
  QTimer::singleShot(measureMs, &loop, &QEventLoop::quit);
  const auto quit =
      QObject::connect(&window, &MainWindow::runFinished, &loop, [&loop, nonlinear](int id) {
        if (id == nonlinear) loop.quit();
      });
  if (!ended) loop.exec();
  const FrameFigures streaming = recorder.stop();
  QObject::disconnect(c);
  QObject::disconnect(quit);
  print(QStringLiteral("  streaming (nonlinear run at %1 ft/s computed in real time, wheel "
                       "panels on, the view following it):")
            .arg(kThesisSpeedFtS));
  print(describe(streaming, QStringLiteral("    ")));
  print(QStringLiteral("  load average at the end: %1").arg(loadAverage()));

  const bool met = playback.framesPerSecond() >= o.goalFps - 0.5;
  print(QStringLiteral("  goal %1 frames/s while playing: %2")
            .arg(o.goalFps)
            .arg(met ? QStringLiteral("met") : QStringLiteral("MISSED")));
  return met ? 0 : 1;
}

}  // namespace rrw::ui
