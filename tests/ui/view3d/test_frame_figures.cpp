// The figures the frame-rate measurements print: percentiles of frame times, and the CPU time of
// threads read from /proc.
#include <QtTest>
#include <array>
#include <cmath>

#include "model/cpu_usage.hpp"
#include "view3d/frame_recorder.hpp"

using namespace rrw::ui;

class TestFrameFigures : public QObject {
  Q_OBJECT

 private slots:
  void spreadIsNearestRank() {
    // 1..100: the 50th value is 50, the 99th 99.
    std::vector<double> v;
    for (int i = 100; i >= 1; --i) v.push_back(i);
    const Spread s = spreadOf(v);
    QCOMPARE(s.p50, 50.0);
    QCOMPARE(s.p99, 99.0);
    QCOMPARE(s.max, 100.0);
    // Three frames of 16.7 ms and one of 40: p50 is a normal frame, p99 and max the slow one.
    const std::array<double, 4> frames = {16.7, 40.0, 16.7, 16.7};
    const Spread f = spreadOf(frames);
    QCOMPARE(f.p50, 16.7);
    QCOMPARE(f.p99, 40.0);
    QCOMPARE(spreadOf({}).max, 0.0);
  }

  void statTicksReadsUserAndSystemTime() {
    // proc(5): pid (comm) state ppid pgrp session tty_nr tpgid flags minflt cminflt majflt
    // cmajflt utime stime ...; the command name may hold spaces and parentheses.
    const std::string line =
        "4242 (llvm pipe) (0)) S 1 4242 4242 0 -1 4194560 100 0 0 0 1234 56 0 0 20 0 3 0";
    QCOMPARE(statTicks(line), std::optional<long long>(1234 + 56));
    QCOMPARE(statTicks("12 (x) R 1 2 3 4 5 6 7 8 9 10 7 3"), std::optional<long long>(10));
    QVERIFY(!statTicks("no parenthesis here"));
    QVERIFY(!statTicks("1 (short) S 1 2"));
    QVERIFY(!statTicks("1 (bad) S 1 2 3 4 5 6 7 8 9 10 x 3"));
  }

  void cpuTimesGrowWithWorkOnTheGuiThread() {
    const CpuTimes before = readCpuTimes();
    QVERIFY(before.mainMs > 0);
    // Spin until the GUI thread's CPU time has grown by 50 ms (ticks are 10 ms), at most 10 s.
    QElapsedTimer wall;
    wall.start();
    volatile double sink = 0;
    CpuTimes d;
    while (wall.elapsed() < 10000) {
      for (int i = 0; i < 1000000; ++i) sink = sink + std::sqrt(static_cast<double>(i));
      d = readCpuTimes() - before;
      if (d.mainMs >= 50) break;
    }
    QVERIFY2(d.mainMs >= 50, qPrintable(QString::number(d.mainMs)));
    QCOMPARE(d.processMs(), d.mainMs + d.renderMs + d.llvmpipeMs + d.otherMs);
  }
};

QTEST_MAIN(TestFrameFigures)
#include "test_frame_figures.moc"
