// The Recordings dock: a synthetic recording written by core's synth is dropped on the
// window, listed and drawn inside the time-history panels; cross-correlation with a linear run at
// the same speed recovers the release shift within one sample; the residual RMS matches a sum
// computed here with stateAt(); a malformed file names its line and changes nothing; a long load
// cancels promptly while the window keeps running; the fit's points appear on the zeta and wn
// speed plots.
#include <QDropEvent>
#include <QFile>
#include <QMessageBox>
#include <QMimeData>
#include <QTreeWidget>
#include <cmath>
#include <fstream>

#include "plot/recording_fit_points.hpp"
#include "plot/recording_overlay.hpp"
#include "plot/residual_plot.hpp"
#include "plot/root_locus_plot.hpp"
#include "plot/time_history_plot.hpp"
#include "recordings/recording_import_dialog.hpp"
#include "recordings/recordings_panel.hpp"
#include "rrw/history_interpolation.hpp"
#include "rrw/recording_profile.hpp"
#include "rrw/recording_synth.hpp"
#include "runs/run_panel.hpp"
#include "ui_test_support.hpp"

using namespace rrw;

namespace {

constexpr double kFps = 0.3048;
constexpr double kSpeed = 19.85 * kFps;
constexpr double kRelease = 0.5;
const QColor kFirstRecordingColour(0x22, 0x22, 0x22);

// A raw four-channel recording made by core's synth (linear model, noise, 12-bit converter) and
// its import profile beside it ("<stem>.profile.json", which the import picks up).
QString writeSynthetic(const QString& dir, const QString& stem, double speed, double release) {
  const Parameters p = thesisParameterSet().values;
  SyntheticRecordingSpec spec;
  spec.speed = speed;
  spec.release_time = release;
  spec.duration = 5;
  spec.sample_rate = 200;
  spec.seed = 11;
  const ImportProfile rig = syntheticRigProfile(p);
  const QString csv = dir + "/" + stem + ".csv";
  std::ofstream(csv.toStdString()) << synthesizeRawRecording(p, spec, rig);
  saveImportProfile((dir + "/" + stem + ".profile.json").toStdString(), rig);
  return csv;
}

void drop(QWidget* target, const QString& file) {
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(file)});
  const QPoint at = target->rect().center();
  QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(target, &enter);
  QVERIFY(enter.isAccepted());
  QDropEvent dropEvent(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(target, &dropEvent);
}

}  // namespace

class TestRecordings : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

  // Imports the synthetic file by a drop on the window; returns the new recording's id.
  int importSynthetic(ui::MainWindow& w, const QString& stem = "synthetic") {
    const QString csv = writeSynthetic(dir_.path(), stem, kSpeed, kRelease);
    ui::RecordingsPanel* panel = w.recordingsPanel();
    QSignalSpy done(panel, &ui::RecordingsPanel::importFinished);
    drop(&w, csv);
    if (!done.wait(20000) || !done.front().at(0).toBool()) return 0;
    return panel->recordings().back().id;
  }

  int runAtRecordingSpeed(ui::MainWindow& w) {
    w.runPanel()->setSpeed(kSpeed);
    w.runPanel()->setDuration(4);
    const int id = w.startRun();
    if (id <= 0 || !test::waitForRun(w, id)) return 0;
    QTest::qWait(20);
    return id;
  }

 private slots:
  void initTestCase() {
    test::useTestPaths();
    QVERIFY(dir_.isValid());
  }

  void droppedRecordingIsListedAndDrawnInThePanels() {
    auto w = test::makeWindow(dir_.filePath("autosave"));
    QVERIFY(w);
    ui::TimeHistoryPlot* plot = w->timeHistoryPlot();
    const QImage before = test::grabPlot(plot);
    const int id = importSynthetic(*w);
    QVERIFY(id > 0);
    ui::RecordingsPanel* panel = w->recordingsPanel();
    QCOMPARE(panel->recordings().size(), std::size_t{1});
    // The dock fits the right column's 300 px of the default layout.
    QVERIFY2(panel->minimumSizeHint().width() <= 300,
             qPrintable(QString::number(panel->minimumSizeHint().width())));
    QCOMPARE(panel->list()->topLevelItemCount(), 1);
    const QTreeWidgetItem* row = panel->list()->topLevelItem(0);
    QCOMPARE(row->text(0), QStringLiteral("synthetic.csv"));
    QCOMPARE(row->text(1), QStringLiteral("x yaw warp"));
    QCOMPARE(row->text(2), QStringLiteral("5.00 s"));
    QCOMPARE(row->text(3), QStringLiteral("19.85 ft/s"));  // from the synth's header comment
    // The release was found (within two samples) and lines up with a run's start.
    const ui::RecordingEntry* e = panel->find(id);
    QVERIFY(e->release);
    QVERIFY2(std::abs(*e->release - kRelease) < 0.01, qPrintable(QString::number(*e->release)));
    QCOMPARE(e->shift, -*e->release);
    for (int p = 0; p < ui::TimeHistoryPlot::PanelCount; ++p)
      QCOMPARE(panel->overlay().pointCount(id, p), 1001);

    const QImage after = test::grabPlot(plot);
    after.save(test::artifactsDir() + "/recording-overlay.png");
    const QList<QRect> areas = plot->panelAreas();
    for (int p = 0; p < ui::TimeHistoryPlot::PanelCount; ++p) {
      // Tolerance 30: the 1 px trace is antialiased; the black axis box (34 away) stays out.
      // At the test window's 800x600 each panel is ~40 px high, the decaying x trace ~110 px.
      const int was = test::countColour(before, areas[p], kFirstRecordingColour, 30);
      const int now = test::countColour(after, areas[p], kFirstRecordingColour, 30);
      QVERIFY2(now > was + 80,
               qPrintable(QStringLiteral("panel %1: %2 -> %3").arg(p).arg(was).arg(now)));
    }
    // Shift + drag slides the recording: 100 px to the right on a time axis of about 5 s
    // (-0.5 .. 4.5 s, the shifted recording's span) over the panel's width.
    QWidget* canvas = plot->findChild<QWidget*>("timeHistoryCanvas");
    QVERIFY(canvas);
    const double before0 = panel->shift();
    const QPoint from = canvas->mapFrom(plot, areas[0].center());
    QTest::mousePress(canvas, Qt::LeftButton, Qt::ShiftModifier, from);
    QTest::mouseMove(canvas, from + QPoint(50, 0));
    QTest::mouseMove(canvas, from + QPoint(100, 0));
    QTest::mouseRelease(canvas, Qt::LeftButton, Qt::ShiftModifier, from + QPoint(100, 0));
    const double expected = 100.0 * 5.0 / areas[0].width();
    QVERIFY2(std::abs(panel->shift() - before0 - expected) < 0.1 * expected,
             qPrintable(QStringLiteral("%1 -> %2, expected +%3")
                            .arg(before0)
                            .arg(panel->shift())
                            .arg(expected)));
    // Hidden, its pixels go; removed, the list and the overlay are empty.
    panel->setRecordingVisible(id, false);
    const QImage hidden = test::grabPlot(plot);
    QVERIFY(test::countColour(hidden, areas[0], kFirstRecordingColour, 30) <
            test::countColour(after, areas[0], kFirstRecordingColour, 30) / 4);
    panel->removeRecording(id);
    QCOMPARE(panel->list()->topLevelItemCount(), 0);
    QCOMPARE(panel->overlay().pointCount(id, 0), 0);
  }

  void crossCorrelationRecoversTheReleaseShift() {
    auto w = test::makeWindow(dir_.filePath("autosave"));
    QVERIFY(w);
    const int run = runAtRecordingSpeed(*w);
    QVERIFY(run > 0);
    QVERIFY(importSynthetic(*w) > 0);
    ui::RecordingsPanel* panel = w->recordingsPanel();
    QCOMPARE(panel->comparedRun(), run);
    panel->setChannel(Channel::X);
    panel->setShift(0.4);  // far off
    QSignalSpy estimated(panel, &ui::RecordingsPanel::shiftEstimated);
    panel->alignByCrossCorrelation();
    QVERIFY(estimated.wait(20000));
    QVERIFY(estimated.front().at(0).toBool());
    // The synth held the truck until 0.5 s; the run starts released at 0: shift -0.5 s, within
    // one 5 ms sample.
    QVERIFY2(std::abs(panel->shift() + kRelease) < 0.005,
             qPrintable(QString::number(panel->shift(), 'f', 5)));
  }

  void residualRmsMatchesAHandSum() {
    auto w = test::makeWindow(dir_.filePath("autosave"));
    QVERIFY(w);
    const int run = runAtRecordingSpeed(*w);
    QVERIFY(run > 0);
    const int id = importSynthetic(*w);
    QVERIFY(id > 0);
    ui::RecordingsPanel* panel = w->recordingsPanel();
    panel->setChannel(Channel::X);
    const double shift = -0.5;
    panel->setShift(shift);
    QVERIFY(panel->residualRms());

    // By hand: every recorded sample that lands inside the run, minus the run's state there.
    const auto sim = w->runSnapshot(run);
    const Recording& rec = *panel->find(id)->data;
    double ss = 0;
    int n = 0;
    for (std::size_t i = 0; i < rec.size(); ++i) {
      const double t = rec.t[i] + shift;
      if (t < sim->front().t || t > sim->back().t) continue;
      const double r = rec.channel(Channel::X)[i] - stateAt(*sim, t)[kX];
      ss += r * r;
      ++n;
    }
    const double rms = std::sqrt(ss / n);
    QCOMPARE(n, 801);  // 0.5 .. 4.5 s of the recording at 200 Hz
    QVERIFY2(std::abs(*panel->residualRms() - rms) < 1e-12 * rms,
             qPrintable(QStringLiteral("%1 vs %2").arg(*panel->residualRms()).arg(rms)));
    // The residual of a model against its own noisy copy is the noise: 0.002 in per lateral
    // transducer, x their mean, so 0.0014 in = 1.2e-4 ft, within 30%.
    QVERIFY2(rms / kFps > 0.7 * 1.18e-4 && rms / kFps < 1.3 * 1.18e-4,
             qPrintable(QString::number(rms / kFps)));
    QCOMPARE(panel->residualPlot()->pointCount(), 801);
    const QImage img = test::grabPlot(panel->residualPlot());
    img.save(test::artifactsDir() + "/recording-residual.png");
    const int dark =
        test::countColour(img, panel->residualPlot()->plotArea(), kFirstRecordingColour, 30);
    QVERIFY2(dark > 100, qPrintable(QString::number(dark)));
  }

  void malformedFileNamesItsLineAndChangesNothing() {
    auto w = test::makeWindow(dir_.filePath("autosave"));
    QVERIFY(w);
    ui::RecordingsPanel* panel = w->recordingsPanel();
    const QString bad = dir_.filePath("bad.csv");
    {
      QFile f(bad);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(
          "# a processed file with a typo\n"
          "t,x,yaw,warp\n"
          "0,0.001,0,0\n"
          "0.01,0.002,0,0\n"
          "0.02,oops,0,0\n"
          "0.03,0.003,0,0\n");
    }
    QSignalSpy done(panel, &ui::RecordingsPanel::importFinished);
    panel->importFile(bad);
    QVERIFY(done.wait(10000));
    QVERIFY(!done.front().at(0).toBool());
    const QString msg = panel->lastError();
    QVERIFY2(msg.contains("bad.csv:5:") && msg.contains("column 2"), qPrintable(msg));
    QVERIFY2(msg.contains("oops"), qPrintable(msg));
    QVERIFY(panel->recordings().empty());
    QCOMPARE(panel->list()->topLevelItemCount(), 0);
    QVERIFY(!panel->loading());
    // The message is shown in a box (not modal to the test), with core's text.
    QMessageBox* box = w->findChild<QMessageBox*>("recordingErrorBox");
    QVERIFY(box);
    QVERIFY(box->text().contains("bad.csv:5:"));
    box->grab().save(test::artifactsDir() + "/recording-error.png");
    box->close();
    // The window carries on: a good file imports next.
    QVERIFY(importSynthetic(*w) > 0);
    QCOMPARE(panel->recordings().size(), std::size_t{1});
  }

  void aLongLoadCancelsAndTheWindowKeepsRunning() {
    auto w = test::makeWindow(dir_.filePath("autosave"));
    QVERIFY(w);
    ui::RecordingsPanel* panel = w->recordingsPanel();
    const QString big = dir_.filePath("long.csv");
    {
      std::ofstream out(big.toStdString());
      out << "t,x,yaw,warp\n";
      char line[96];
      for (int i = 0; i < 2'000'000; ++i) {
        const int len = std::snprintf(line, sizeof line, "%.4f,%.6f,%.6f,%.6f\n", i * 1e-4,
                                      1e-3 * std::sin(i * 1e-3), 0.0, 0.0);
        out.write(line, len);
      }
    }
    // The GUI thread's heartbeat: the largest gap between 10 ms timer ticks while loading.
    QElapsedTimer beat;
    qint64 worstGap = 0;
    QTimer timer;
    timer.setInterval(10);
    connect(&timer, &QTimer::timeout, [&] { worstGap = std::max(worstGap, beat.restart()); });
    QSignalSpy done(panel, &ui::RecordingsPanel::importFinished);
    beat.start();
    timer.start();
    panel->importFile(big);
    QVERIFY(panel->loading());
    QTest::qWait(400);
    QVERIFY2(panel->loading(), "the 2-million-row file should still be loading");
    QElapsedTimer cancelTime;
    cancelTime.start();
    panel->cancelImport();
    QVERIFY(done.wait(5000));
    const qint64 took = cancelTime.elapsed();
    timer.stop();
    QVERIFY(!done.front().at(0).toBool());
    QCOMPARE(done.front().at(1).toString(), QStringLiteral("cancelled"));
    QVERIFY2(took < 1000, qPrintable(QStringLiteral("cancel took %1 ms").arg(took)));
    QVERIFY2(worstGap < 250, qPrintable(QStringLiteral("GUI thread stalled %1 ms").arg(worstGap)));
    QVERIFY(!panel->loading());
    QVERIFY(panel->recordings().empty());
    qInfo("cancel took %lld ms; longest GUI-thread gap while loading %lld ms", took, worstGap);
  }

  void fitResultsAppearOnTheSpeedPlots() {
    auto w = test::makeWindow(dir_.filePath("autosave"));
    QVERIFY(w);
    const int run = runAtRecordingSpeed(*w);
    QVERIFY(run > 0);
    QVERIFY(importSynthetic(*w) > 0);
    ui::RecordingsPanel* panel = w->recordingsPanel();
    ui::RootLocusPlot* locus = w->rootLocusPlot();
    const QList<QRect> areas = locus->panelAreas();
    const QColor purple = ui::recordingFitColour();
    const QImage before = test::grabPlot(locus);
    panel->setChannel(Channel::X);
    QSignalSpy fitted(panel, &ui::RecordingsPanel::fitFinished);
    panel->fitSelected();
    QVERIFY(fitted.wait(20000));
    QVERIFY(fitted.front().at(0).toBool());
    const DecayFit& fit =
        panel->fitOf({ui::FitSource::Recording, panel->selectedRecording()}, Channel::X)->fit;
    // The synth's header: the linear model's hunting mode at 19.85 ft/s is zeta 0.0770,
    // wn 11.3546 rad/s; the fit of a noisy, drift-biased record lands within its 95% interval
    // plus the documented drift bias (docs/recordings.md: ~5e-4 in zeta, 0.005 rad/s in wn).
    QVERIFY2(std::abs(fit.value.zeta - 0.0770) < 1.96 * fit.standard_error.zeta + 1e-3,
             qPrintable(QString::number(fit.value.zeta)));
    QVERIFY2(std::abs(fit.value.wn - 11.3546) < 1.96 * fit.standard_error.wn + 0.01,
             qPrintable(QString::number(fit.value.wn)));
    QVERIFY(panel->fitText().contains(QString::number(fit.value.zeta, 'f', 4)));
    QCOMPARE(panel->fitPoints().pointCount(), 1);

    const QImage after = test::grabPlot(locus);
    after.save(test::artifactsDir() + "/recording-fit-locus.png");
    for (int p : {ui::RootLocusPlot::DampingPanel, ui::RootLocusPlot::FrequencyPanel}) {
      const int was = test::countColour(before, areas[p], purple, 10);
      const int now = test::countColour(after, areas[p], purple, 10);
      QVERIFY2(was == 0 && now > 30,
               qPrintable(QStringLiteral("panel %1: %2 -> %3").arg(p).arg(was).arg(now)));
    }
    QVERIFY(w->saveScreenshot(test::artifactsDir() + "/recordings-window.png"));
  }

  void importDialogPreviewsTheFile() {
    const QString csv = writeSynthetic(dir_.path(), "dialog", kSpeed, kRelease);
    ui::RecordingImportDialog dialog(csv);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    QTRY_VERIFY_WITH_TIMEOUT(!dialog.checking(), 10000);  // the file is read on the worker
    const ui::RecordingImportRequest r = dialog.request();
    QCOMPARE(r.path, csv);
    QVERIFY(r.profilePath.endsWith("dialog.profile.json"));
    QCOMPARE(ui::resolvedKind(r), ui::RecordingFileKind::Raw);
    dialog.grab().save(test::artifactsDir() + "/recording-import-dialog.png");
  }
};

QTEST_MAIN(TestRecordings)
#include "test_recordings.moc"
