// The integration points another view (the 3D truck, a playback bar) plugs into: a dock slot, the
// plots' time cursor as a slot/signal pair, and immutable run snapshots.
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>

#include "model/run_store.hpp"
#include "plot/time_history_plot.hpp"
#include "runs/run_panel.hpp"
#include "shell/startup_run.hpp"
#include "ui_test_support.hpp"

using namespace rrw;

class TestIntegrationApi : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

 private slots:
  void initTestCase() { test::useTestPaths(); }

  void addViewDockPutsTheViewInTheLayoutAndTheViewMenu() {
    auto w = test::makeWindow(dir_.path());
    QVERIFY(w);
    auto* view = new QLabel(QStringLiteral("3D"));
    QDockWidget* dock = w->addViewDock(view, QStringLiteral("3D View"));
    QVERIFY(dock);
    QCOMPARE(dock->widget(), view);
    QCOMPARE(dock->objectName(), QStringLiteral("viewDock_3d_view"));
    QTRY_VERIFY(view->isVisible());
    bool inMenu = false;
    for (QAction* menu : w->menuBar()->actions())
      if (menu->menu())
        for (QAction* a : menu->menu()->actions()) inMenu = inMenu || a == dock->toggleViewAction();
    QVERIFY(inMenu);
  }

  void timeCursorIsASlotAndASignal() {
    auto w = test::makeWindow(dir_.path());
    QVERIFY(w);
    w->runPanel()->setDuration(2);
    w->runPanel()->setPace(0);
    const int id = w->startRun();
    QVERIFY(test::waitForRun(*w, id));

    QSignalSpy moved(w.get(), &ui::MainWindow::timeCursorMoved);
    w->setTimeCursor(1.25);  // a playback bar drives the plots: no echo back
    QCOMPARE(w->timeHistoryPlot()->timeCursor(), 1.25);
    QCOMPARE(moved.count(), 0);

    // A click on a time panel moves the cursor and tells the other views.
    ui::TimeHistoryPlot* plot = w->timeHistoryPlot();
    QWidget* canvas = plot->findChild<QWidget*>(QStringLiteral("timeHistoryCanvas"));
    QVERIFY(canvas);
    const QRect panel = plot->panelAreas().at(ui::TimeHistoryPlot::YawPanel);
    const QPoint at = canvas->mapFrom(plot, panel.center());
    QTest::mouseClick(canvas, Qt::LeftButton, {}, at);
    QCOMPARE(moved.count(), 1);
    const double t = moved.first().at(0).toDouble();
    QVERIFY2(std::abs(t - 1.0) < 0.05, qPrintable(QString::number(t)));  // the middle of 0..2 s
    QCOMPARE(plot->timeCursor(), t);
  }

  void snapshotsAreImmutableAndOutliveTheRun() {
    auto w = test::makeWindow(dir_.path());
    QVERIFY(w);
    w->runPanel()->setDuration(0.5);
    w->runPanel()->setPace(0);
    QSignalSpy current(w.get(), &ui::MainWindow::currentRunChanged);
    const int id = w->startRun();
    QVERIFY(test::waitForRun(*w, id));
    QCOMPARE(w->currentRun(), id);
    QVERIFY(!current.isEmpty());
    std::shared_ptr<const TimeHistory> snap = w->runSnapshot(id);
    QCOMPARE(snap->size(), std::size_t{501});
    QCOMPARE(w->runSnapshot(id).get(), snap.get());  // a finished run is joined once
    w.reset();
    QCOMPARE(snap->back().t, 0.5);
  }

  // The GUI's --run/--speed/--duration/--cursor (the docs' screenshots of runs use them).
  void startupRunArgumentsAreParsedWithTheirUnits() {
    auto ok = ui::parseStartupRun(QStringLiteral("Nonlinear"), QStringLiteral("30"),
                                  QStringLiteral("4"), QStringLiteral("2.5"));
    QVERIFY(ok.run);
    QCOMPARE(ok.run->model, ui::ModelKind::Nonlinear);
    QCOMPARE(*ok.run->speed, 30 * 0.3048);  // ft/s in, m/s out
    QCOMPARE(*ok.run->duration, 4.0);
    QCOMPARE(*ok.run->cursor, 2.5);
    auto defaults = ui::parseStartupRun(QStringLiteral("linear"), {}, {}, {});
    QVERIFY(defaults.run && !defaults.run->speed && !defaults.run->duration);

    const struct {
      const char *model, *speed, *duration, *cursor, *names;
    } bad[] = {{"quadratic", "", "", "", "--run"},      {"linear", "0", "", "", "--speed"},
               {"linear", "-3", "", "", "--speed"},     {"linear", "fast", "", "", "--speed"},
               {"linear", "nan", "", "", "--speed"},    {"linear", "", "0", "", "--duration"},
               {"linear", "", "inf", "", "--duration"}, {"linear", "", "", "-1", "--cursor"}};
    for (const auto& b : bad) {
      auto r = ui::parseStartupRun(QString::fromLatin1(b.model), QString::fromLatin1(b.speed),
                                   QString::fromLatin1(b.duration), QString::fromLatin1(b.cursor));
      QVERIFY2(!r.run, b.names);
      QVERIFY2(r.error.startsWith(QLatin1String(b.names)), qPrintable(r.error));
    }
  }

  void aStartupRunRunsAndMovesTheCursorWhenDone() {
    auto w = test::makeWindow(dir_.path());
    QVERIFY(w);
    auto run = ui::parseStartupRun(QStringLiteral("linear"), QStringLiteral("25"),
                                   QStringLiteral("1"), QStringLiteral("0.75"))
                   .run;
    QVERIFY(run);
    bool finished = false;
    QSignalSpy moved(w.get(), &ui::MainWindow::timeCursorMoved);  // the other views follow
    QVERIFY(ui::startStartupRun(*w, *run, [&finished](bool completed) { finished = completed; }));
    QTRY_VERIFY_WITH_TIMEOUT(finished, 20000);
    const ui::RunRecord& r = w->runStore().runs().back();
    QCOMPARE(r.status, ui::RunStatus::Completed);
    QCOMPARE(r.request.model, ui::ModelKind::Linear);
    QCOMPARE(r.request.speed, 25 * 0.3048);
    QCOMPARE(r.sampleCount, std::size_t{1001});  // 1 s at the panel's 1 ms step
    QCOMPARE(w->timeHistoryPlot()->timeCursor(), 0.75);
    QCOMPARE(moved.count(), 1);
    QCOMPARE(moved.first().at(0).toDouble(), 0.75);
  }
};

QTEST_MAIN(TestIntegrationApi)
#include "test_integration_api.moc"
