// The guided demo, end to end as a teacher runs it: Next through every step, each doing what its
// text says, on a rig that simulates flat out (a fast clock). What each step claims is checked on
// the model's own state: the push at 20 ft/s dies away; the search finds flange contact near the
// model's hunting speed (38 ft/s for the thesis truck on the contact table,
// docs/nonlinear-model.md); at 40 ft/s the centred truck stays centred until the demo kicks it,
// then flange contact; three warp bars at 37 ft/s: no flange contact; one bar: flange contact; the
// last step's table shows Table 4.
#include <QPushButton>
#include <QtTest>

#include "live/live_demo.hpp"
#include "live/live_rig_panel.hpp"
#include "live_test_support.hpp"
#include "ui_test_support.hpp"

using namespace rrw;
using namespace rrw::ui;
using rrw::test::waitFor;

namespace {
constexpr double ft = kMetresPerFoot;
constexpr int kLong = 240000;  // ms: generous for the ASan build on a shared machine
}  // namespace

class TestLiveDemo : public QObject {
  Q_OBJECT

  // Simulated seconds from now on.
  static bool runFor(LiveRigPanel& p, double seconds) {
    const double t = p.lastStatus().t;
    return waitFor([&] { return p.lastStatus().t > t + seconds; }, kLong);
  }
  static bool reachTarget(LiveRigPanel& p, double speed) {
    return waitFor([&] { return std::abs(p.lastStatus().speed - speed) < 1e-9; }, kLong);
  }

 private slots:
  void initTestCase() { rrw::test::useTestPaths(); }

  void demoRunsEndToEnd() {
    LiveRigPanel::Options o;
    o.clock = std::make_shared<rrw::test::FastLiveClock>(50.0);
    LiveRigPanel panel(o);
    panel.resize(1280, 900);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    LiveDemo& demo = *panel.demo();
    LiveDemoPane& pane = *panel.demoPane();
    QVERIFY(!pane.isVisible());

    // Step 1: the Guided demo button is all it takes; it starts the rig.
    auto* button = [&] {
      for (auto* b : panel.findChildren<QPushButton*>())
        if (b->text() == QStringLiteral("Guided demo")) return b;
      return static_cast<QPushButton*>(nullptr);
    }();
    QVERIFY(button);
    QTest::mouseClick(button, Qt::LeftButton);
    QVERIFY(pane.isVisible());
    QVERIFY(!button->isVisible());  // the pane takes the controls' column
    QVERIFY(panel.isRunning());
    QCOMPARE(demo.currentStep(), 0);
    QVERIFY(pane.shownTitle().startsWith(QStringLiteral("1. ")));
    QVERIFY(!pane.backButton()->isEnabled());
    QVERIFY(reachTarget(panel, 20 * ft));
    QVERIFY(waitFor([&] { return panel.lastStatus().motion.amplitude > 2e-3; }, kLong));  // kicked
    QVERIFY(runFor(panel, 8));
    QCOMPARE(panel.lastStatus().motion.cls, LiveClass::Stable);
    QVERIFY(panel.lastStatus().motion.amplitude < 1e-3);  // died away from 3 mm

    // Step 2: the search.
    QTest::mouseClick(pane.nextButton(), Qt::LeftButton);
    QCOMPARE(demo.currentStep(), 1);
    QVERIFY(waitFor([&] { return demo.foundHuntingSpeed().has_value(); }, kLong));
    const double found = *demo.foundHuntingSpeed() / ft;
    QVERIFY2(found >= 37 && found <= 41, qPrintable(QString::number(found)));
    QCOMPARE(panel.lastStatus().motion.cls, LiveClass::FlangeContact);
    QVERIFY(
        pane.shownText().contains(QStringLiteral("Flange contact at %1").arg(found, 0, 'f', 1)));
    QVERIFY(std::abs(panel.speedTarget() / ft - found) < 0.051);  // held there

    // Step 3: stable past it, until kicked.
    QTest::mouseClick(pane.nextButton(), Qt::LeftButton);
    QCOMPARE(demo.plan(2).speed, 40 * ft);
    QVERIFY(reachTarget(panel, 40 * ft));
    QVERIFY(runFor(panel, 3));
    QCOMPARE(panel.lastStatus().motion.cls, LiveClass::Stable);
    QCOMPARE(panel.amplitudeText(), QStringLiteral("centred"));
    QVERIFY(
        waitFor([&] { return panel.lastStatus().motion.cls == LiveClass::FlangeContact; }, kLong));

    // Step 4: three warp bars at 37 ft/s.
    QTest::mouseClick(pane.nextButton(), Qt::LeftButton);
    QVERIFY(waitFor([&] { return panel.lastStatus().setup == "vt-1989-yaw350-warp682.8"; }, kLong));
    QVERIFY(reachTarget(panel, 37 * ft));
    QVERIFY(waitFor([&] { return panel.lastStatus().motion.amplitude > 2e-3; }, kLong));  // kicked
    QVERIFY(runFor(panel, 8));
    QVERIFY(panel.lastStatus().motion.cls != LiveClass::FlangeContact);
    QCOMPARE(panel.criticalText(), QStringLiteral("47.2 ft/s"));  // Table 8 LINMOD: 47

    // Step 5: one warp bar, same speed, same push.
    QTest::mouseClick(pane.nextButton(), Qt::LeftButton);
    QVERIFY(waitFor([&] { return panel.lastStatus().setup == "vt-1989-yaw350-warp227.6"; }, kLong));
    QVERIFY(runFor(panel, 8));
    QCOMPARE(panel.lastStatus().motion.cls, LiveClass::FlangeContact);

    // Step 6: Table 4.
    QTest::mouseClick(pane.nextButton(), Qt::LeftButton);
    QCOMPARE(demo.currentStep(), 5);
    QVERIFY(!pane.nextButton()->isEnabled());
    const QString table = pane.shownText();
    // Table 4's measured column, in the setups' order (the thesis text, chapter 4).
    const QString rig = table;
    int at = 0;
    for (const char* measured : {"<b>18</b>", "<b>20</b>", "<b>23</b>", "<b>24</b>", "<b>33</b>",
                                 "<b>36</b>", "<b>41</b>"}) {
      const int next = rig.indexOf(QLatin1String(measured), at);
      QVERIFY2(next > at || (at == 0 && next >= 0), measured);
      at = next;
    }
    QVERIFY(table.contains(QStringLiteral("41.2")));  // the thesis truck's linear critical speed
    QVERIFY(table.contains(QStringLiteral("<td align=center>%1</td></tr>").arg(found, 0, 'f', 0)));
    QVERIFY(waitFor([&] { return panel.lastStatus().setup == "vt-1989"; }, kLong));
    QTest::qWait(100);
    QVERIFY(panel.grab().save(rrw::test::artifactPath(QStringLiteral("live_demo_table.png"))));

    // Back goes to step 5 and drives it again.
    QTest::mouseClick(pane.backButton(), Qt::LeftButton);
    QCOMPARE(demo.currentStep(), 4);
    QVERIFY(waitFor([&] { return panel.lastStatus().setup == "vt-1989-yaw350-warp227.6"; }, kLong));
    QVERIFY(panel.grab().save(rrw::test::artifactPath(QStringLiteral("live_demo_step5.png"))));
    // End demo: the controls come back, the rig keeps running.
    for (auto* b : pane.findChildren<QPushButton*>())
      if (b->text() == QStringLiteral("End demo")) QTest::mouseClick(b, Qt::LeftButton);
    QVERIFY(!pane.isVisible());
    QVERIFY(button->isVisible());
    QVERIFY(panel.isRunning());
    panel.stop();
  }
};

QTEST_MAIN(TestLiveDemo)
#include "test_live_demo.moc"
