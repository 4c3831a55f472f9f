// The live rig's 3D view under Xvfb (label gl): it follows the running truck. The view's image
// must change as the truck hunts, and show the rolling snapshot's newest time.
#include <QtTest>

#include "live_rig_panel.hpp"
#include "live_test_support.hpp"
#include "ui_test_support.hpp"
#include "view3d/truck_view.hpp"

using namespace rrw;
using namespace rrw::ui;
using rrw::test::waitFor;

class TestLiveRigGl : public QObject {
  Q_OBJECT

 private slots:
  void viewFollowsTheLiveTruck() {
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
      QSKIP("needs OpenGL (run under xvfb-run)");
    LiveRigPanel::Options o;
    o.clock = std::make_shared<rrw::test::FastLiveClock>(50.0);
    LiveRigPanel panel(o);
    panel.resize(1280, 800);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    TruckView* view = panel.truckView();
    QVERIFY(view);
    panel.start();
    panel.setSpeedTarget(40 * kMetresPerFoot);
    QVERIFY(waitFor([&] { return panel.lastStatus().speed >= 40 * kMetresPerFoot - 1e-9; }, 120000));
    panel.kick();
    const double t = panel.lastStatus().t;
    QVERIFY(waitFor([&] { return panel.lastStatus().t > t + 5; }, 120000));
    // The view shows the newest sample of a bounded snapshot (2 s).
    QVERIFY(view->run());
    QVERIFY(view->run()->back().t - view->run()->front().t <= 2.0 + 1e-9);
    QCOMPARE(view->time(), view->run()->back().t);
    const QImage a = view->renderImage();
    QTest::qWait(150);
    const QImage b = view->renderImage();
    panel.stop();
    QVERIFY(!a.isNull());
    QCOMPARE(a.size(), b.size());
    const int changed = rrw::test::countDifferent(a, b, a.rect());
    QVERIFY2(changed > 200, qPrintable(QString::number(changed)));  // the truck moved
    QVERIFY(panel.grab().save(rrw::test::artifactPath(QStringLiteral("live_rig_gl.png"))));
  }
};

QTEST_MAIN(TestLiveRigGl)
#include "test_live_rig_gl.moc"
