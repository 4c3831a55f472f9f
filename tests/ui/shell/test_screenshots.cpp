// Screenshots of the main window in its main states, saved to $RRW_TEST_ARTIFACTS, with checks
// that the curves are really drawn: the curve colours inside each plot's axis rectangle, and a
// change between two states.
#include <QSlider>
#include <cmath>
#include <numbers>

#include "model/palette.hpp"
#include "parameters/whatif_panel.hpp"
#include "plot/root_locus_plot.hpp"
#include "plot/time_history_plot.hpp"
#include "runs/run_panel.hpp"
#include "ui_test_support.hpp"

using namespace rrw;

namespace {
QRect inWindow(const QWidget* window, const QWidget* plot, const QRect& r) {
  return QRect(plot->mapTo(window, r.topLeft()), r.size());
}

QImage shoot(ui::MainWindow& w, const QString& name) {
  const QString path = QDir(test::artifactsDir()).filePath(name);
  if (!w.saveScreenshot(path)) return {};
  qInfo("wrote %s", qPrintable(path));
  return QImage(path).convertToFormat(QImage::Format_RGB32);
}
}  // namespace

class TestScreenshots : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

 private slots:
  void initTestCase() { test::useTestPaths(); }

  void criticalLabelStaysInsideThePlane_data() {
    QTest::addColumn<QSize>("size");
    QTest::newRow("default 1280x800") << QSize(1280, 800);
    QTest::newRow("narrow 1100x760") << QSize(1100, 760);
  }

  void criticalLabelStaysInsideThePlane() {
    // The "critical 41.17 ft/s" label moves to whichever side of the crossing has room (or
    // takes two lines), so the plane never clips it, however narrow the central column.
    QFETCH(QSize, size);
    auto w = test::makeWindow(dir_.path());
    QVERIFY(w);
    w->resize(size);
    const QImage shot =
        shoot(*w, QStringLiteral("locus-%1x%2.png").arg(size.width()).arg(size.height()));
    QVERIFY(!shot.isNull());
    const ui::RootLocusPlot* locus = w->rootLocusPlot();
    const QRect plane = locus->panelAreas()[ui::RootLocusPlot::ComplexPlane];
    const QRect label = locus->criticalLabelArea();
    QVERIFY(!label.isEmpty());
    QVERIFY2(plane.contains(label),
             qPrintable(QStringLiteral("label (%1,%2 %3x%4) outside the plane (%5,%6 %7x%8)")
                            .arg(label.x())
                            .arg(label.y())
                            .arg(label.width())
                            .arg(label.height())
                            .arg(plane.x())
                            .arg(plane.y())
                            .arg(plane.width())
                            .arg(plane.height())));
    // ...and it is drawn there: the critical colour inside the label's box.
    QVERIFY(test::countColour(shot, inWindow(w.get(), locus, label), ui::criticalColour(), 40) >
            10);
  }

  // A plot resized several times between two paints (one layout pass of a splitter) knows its
  // new geometry at once and draws its curve at the final size when it is painted.
  void aResizedPlotIsDrawnAtItsNewSize() {
    QWidget host;
    host.resize(900, 600);
    auto* plot = new ui::TimeHistoryPlot(UnitSystem::Imperial, &host);
    plot->setGeometry(0, 0, 400, 300);
    host.show();
    QVERIFY(QTest::qWaitForWindowExposed(&host));
    const QColor colour(0x1f, 0x77, 0xb4);
    plot->addRun(1, QStringLiteral("sine"), colour, 2.0, 1e-3);
    TimeHistory h;
    for (int i = 0; i <= 2000; ++i) {
      Sample s;
      s.t = i * 1e-3;
      s.q[kX] = 0.01 * std::sin(2 * std::numbers::pi * 2 * s.t);
      h.push_back(s);
    }
    plot->appendSamples(1, h);
    QCoreApplication::processEvents();
    for (int width : {500, 600, 700, 850}) plot->resize(width, 550);
    const QRect area = plot->panelAreas()[ui::TimeHistoryPlot::LateralPanel];
    QVERIFY2(area.right() > 700 && area.right() < 850,
             qPrintable(QStringLiteral("lateral panel ends at x = %1").arg(area.right())));
    const QImage shot = plot->grab().toImage().convertToFormat(QImage::Format_RGB32);
    QCOMPARE(shot.width(), 850);
    QVERIFY2(test::countColour(shot, area.adjusted(area.width() * 3 / 4, 0, 0, 0), colour, 40) > 30,
             "no curve in the right quarter of the resized panel");
  }

  void mainStates() {
    auto w = test::makeWindow(dir_.path());
    QVERIFY(w);
    QCOMPARE(w->size(), QSize(1280, 800));
    const ui::RootLocusPlot* locus = w->rootLocusPlot();
    const ui::TimeHistoryPlot* time = w->timeHistoryPlot();

    // 1. Default: the root locus computed, no runs yet.
    const QImage start = shoot(*w, "main-default.png");
    QVERIFY(!start.isNull());
    const QList<QRect> lp = locus->panelAreas();
    QCOMPARE(lp.size(), 3);
    const QRect plane = inWindow(w.get(), locus, lp[ui::RootLocusPlot::ComplexPlane]);
    const QRect damping = inWindow(w.get(), locus, lp[ui::RootLocusPlot::DampingPanel]);
    const QRect frequency = inWindow(w.get(), locus, lp[ui::RootLocusPlot::FrequencyPanel]);
    QVERIFY(plane.width() > 150 && plane.height() > 150);
    // Hunting trace and speed-coloured eigenvalues (both ends of the colour scale).
    QVERIFY(test::countColour(start, plane, ui::huntingColour()) > 50);
    QVERIFY(test::countColour(start, plane, ui::speedColour(0.02), 20) > 10);
    QVERIFY(test::countColour(start, plane, ui::speedColour(0.98), 20) > 10);
    QVERIFY(test::countColour(start, plane, ui::criticalColour()) > 10);
    // Damping ratio and natural frequency against speed with Table 2 and Table 6 points.
    for (const QRect& r : {damping, frequency}) {
      QVERIFY(test::countColour(start, r, ui::huntingColour()) > 50);
      QVERIFY(test::countColour(start, r, ui::table2Colour()) > 20);
      QVERIFY(test::countColour(start, r, ui::table6Colour()) > 10);
    }
    for (const QRect& r : time->panelAreas())
      QCOMPARE(test::countColour(start, inWindow(w.get(), time, r), ui::runColour(0)), 0);

    // 2. After a run: the run's colour in all three time panels.
    w->runPanel()->setDuration(5);
    w->runPanel()->setPace(0);
    const int first = w->startRun();
    QVERIFY(test::waitForRun(*w, first));
    const QImage afterRun = shoot(*w, "main-after-run.png");
    for (const QRect& r : time->panelAreas())
      QVERIFY(test::countColour(afterRun, inWindow(w.get(), time, r), ui::runColour(0)) > 100);

    // 3. What-if: a softer yaw bar moves the locus; the plane's pixels change.
    QSlider* yaw = w->whatIfPanel()->slider("yaw_stiffness");
    yaw->setValue(yaw->value() / 3);
    const QImage whatIf = shoot(*w, "main-whatif-yaw.png");
    const int changed = test::countDifferent(afterRun, whatIf, plane);
    QVERIFY2(changed > 500, qPrintable(QStringLiteral("%1 pixels changed").arg(changed)));
    QVERIFY(test::countColour(whatIf, plane, ui::huntingColour()) > 50);

    // 4. Two runs overlaid, in SI units.
    w->setUnits(UnitSystem::SI);
    w->runPanel()->setSpeed(toSi(35.0, Dimension::Speed, UnitSystem::Imperial));
    const int second = w->startRun();
    QVERIFY(test::waitForRun(*w, second));
    const QImage two = shoot(*w, "main-two-runs-si.png");
    for (const QRect& r : time->panelAreas()) {
      const QRect area = inWindow(w.get(), time, r);
      QVERIFY(test::countColour(two, area, ui::runColour(0)) > 50);
      QVERIFY(test::countColour(two, area, ui::runColour(1)) > 50);
    }
  }
};

QTEST_MAIN(TestScreenshots)
#include "test_screenshots.moc"
