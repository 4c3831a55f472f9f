// The one long test (label "long"): the live rig paces itself to real time. 10 s of wall time
// at 1x must give 10 s of simulated time within 5% (the live rig's pacing goal), and 4 s at 0.25x
// must give 1 s within 5%, with the real steady clock and the real worker thread.
#include <QElapsedTimer>
#include <QtTest>

#include "live_test_support.hpp"
#include "model/live_rig_worker.hpp"
#include "rrw/presets.hpp"

using namespace rrw;
using namespace rrw::ui;

class TestLivePacing : public QObject {
  Q_OBJECT

  static double pace(LiveRigWorker& w, double wallSeconds) {
    const double t0 = w.peekStatus().t;
    QElapsedTimer clock;
    w.start();
    clock.start();
    QTest::qWait(static_cast<int>(wallSeconds * 1000));
    w.stop();
    const double wall = clock.nsecsElapsed() * 1e-9;
    const LiveUpdate u = w.take();
    const double sim = u.status.t - t0;
    qInfo("wall %.3f s, simulated %.3f s, ratio %.4f, slow motion %.2f, dropped %.3f s", wall, sim,
          sim / wall, w.slowMotion(), u.dropped_time);
    return sim / wall;
  }

 private slots:
  void realTimeWithinFivePercent() {
    const ParameterSet p = thesisParameterSet();
    LiveSettings s;
    s.initial_speed = 35 * kMetresPerFoot;  // hunting: the model works hardest
    LiveRigWorker w(p.name, p.values, s);
    w.post(Kick{KickKind::Displacement, 3e-3});
    const double ratio = pace(w, 10.0);
    QVERIFY2(std::abs(ratio - 1.0) < 0.05, qPrintable(QString::number(ratio)));
    w.setSlowMotion(0.25);
    const double slow = pace(w, 4.0);
    QVERIFY2(std::abs(slow / 0.25 - 1.0) < 0.05, qPrintable(QString::number(slow)));
  }
};

QTEST_MAIN(TestLivePacing)
#include "test_live_pacing.moc"
