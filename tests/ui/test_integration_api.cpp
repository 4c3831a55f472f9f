// The integration points another view (the 3D truck, a playback bar) plugs into: a dock slot, the
// plots' time cursor as a slot/signal pair, and immutable run snapshots.
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>

#include "plot/time_history_plot.hpp"
#include "run_panel.hpp"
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
};

QTEST_MAIN(TestIntegrationApi)
#include "test_integration_api.moc"
