// The last-chance handler: an exception thrown in a slot is reported and the event loop goes on.
#include <QTimer>
#include <QtTest>
#include <stdexcept>

#include "shell/guarded_application.hpp"

using rrw::ui::GuardedApplication;

class TestGuardedApplication : public QObject {
  Q_OBJECT

 private slots:
  void anExceptionInASlotIsReportedAndTheLoopGoesOn() {
    auto* app = static_cast<GuardedApplication*>(QCoreApplication::instance());
    QStringList reports;
    app->setReporter([&reports](const QString& what) { reports << what; });
    const int before = app->exceptionsCaught();

    QTimer::singleShot(0, this, [] { throw std::out_of_range("stod"); });
    QTimer::singleShot(0, this, [] { throw 42; });
    bool ranAfter = false;
    QTimer::singleShot(5, this, [&ranAfter] { ranAfter = true; });
    QTRY_VERIFY(ranAfter);

    QCOMPARE(app->exceptionsCaught() - before, 2);
    QCOMPARE(reports.size(), 2);
    QVERIFY2(reports[0].contains(QLatin1String("stod")), qPrintable(reports[0]));
    QVERIFY2(reports[1].contains(QLatin1String("unknown")), qPrintable(reports[1]));
    app->setReporter({});
  }
};

int main(int argc, char** argv) {
  GuardedApplication app(argc, argv);
  TestGuardedApplication test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_guarded_application.moc"
