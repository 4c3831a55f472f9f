#include <QtTest>

#include "rrw/presets.hpp"
#include "shell/main_window.hpp"

class TestMainWindow : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void titleNamesTheParameterSet() {
    rrw::ui::MainWindow w(rrw::thesisParameterSet());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY2(w.windowTitle().contains("vt-1989"), qPrintable(w.windowTitle()));
  }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
