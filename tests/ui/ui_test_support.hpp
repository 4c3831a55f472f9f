// Helpers shared by the widget tests: a window with throw-away settings and autosaves, waiting
// for runs, and looking for a colour inside a plot's area.
#pragma once

#include <QColor>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QRect>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <memory>

#include "model/run_request.hpp"
#include "model/run_store.hpp"
#include "rrw/presets.hpp"
#include "rrw/state.hpp"
#include "rrw/units.hpp"
#include "shell/main_window.hpp"

namespace rrw::test {

// Settings and data go to the test locations, never the user's, and each test program to its
// own: ctest runs them in parallel, and one program's remembered import profile (or its cleared
// profiles folder) must not show up in another's dialog halfway through.
inline void useTestPaths() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("rollerrig-tests"));
  QCoreApplication::setApplicationName(
      QStringLiteral("rollerrig-tests-") +
      QFileInfo(QCoreApplication::applicationFilePath()).completeBaseName());
}

inline std::unique_ptr<ui::MainWindow> makeWindow(const QString& autosaveDir,
                                                  ParameterSet set = thesisParameterSet()) {
  ui::MainWindow::Options options;
  options.restoreSettings = false;
  options.autosaveDirectory = autosaveDir;
  auto w = std::make_unique<ui::MainWindow>(std::move(set), options);
  w->show();
  if (!QTest::qWaitForWindowExposed(w.get())) return nullptr;
  return w;
}

// Pixels within `tolerance` (per channel) of `colour` inside `area` of `image`.
inline int countColour(const QImage& image, const QRect& area, const QColor& colour,
                       int tolerance = 12) {
  int n = 0;
  const QRect r = area.intersected(image.rect());
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - colour.red()) <= tolerance &&
          std::abs(c.green() - colour.green()) <= tolerance &&
          std::abs(c.blue() - colour.blue()) <= tolerance)
        ++n;
    }
  return n;
}

// Pixels that differ between two images of the same size inside `area`.
inline int countDifferent(const QImage& a, const QImage& b, const QRect& area) {
  int n = 0;
  const QRect r = area.intersected(a.rect()).intersected(b.rect());
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x)
      if (a.pixel(x, y) != b.pixel(x, y)) ++n;
  return n;
}

// A plot as drawn after the event-loop pass that replots it.
inline QImage grabPlot(QWidget* plot) {
  QTest::qWait(60);
  return plot->grab().toImage();
}

// A nonlinear run of the thesis truck at 19.85 ft/s (the thesis's Figure 15 case) from
// `initial`, 1 ms steps, unpaced: it reaches the wheel panels.
inline ui::RunRequest nonlinearRequest(const State& initial, double duration) {
  ui::RunRequest r;
  r.model = ui::ModelKind::Nonlinear;
  r.parameters = thesisParameterSet();
  r.speed = toSi(19.85, Dimension::Speed, UnitSystem::Imperial);
  r.duration = duration;
  r.step = 1e-3;
  r.initial = initial;
  r.pace = 0;
  return r;
}

inline QString artifactsDir() {
  QString dir = qEnvironmentVariable("RRW_TEST_ARTIFACTS");
  if (dir.isEmpty()) dir = QDir::temp().filePath(QStringLiteral("rrw-test-artifacts"));
  QDir().mkpath(dir);
  return dir;
}

// Waits for run `id` to leave the queued and running states; false on timeout.
inline bool waitForRun(ui::MainWindow& w, int id, int timeoutMs = 20000) {
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < timeoutMs) {
    const ui::RunRecord* r = w.runStore().find(id);
    if (!r) return false;
    if (r->status != ui::RunStatus::Queued && r->status != ui::RunStatus::Running) return true;
    QTest::qWait(5);
  }
  return false;
}

}  // namespace rrw::test
