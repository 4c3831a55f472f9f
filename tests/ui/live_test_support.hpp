// Helpers for the live rig's widget tests: a clock that runs fast (so the rig simulates as fast
// as the machine allows), waiting on a condition, and where the artifacts go.
#pragma once

#include <QDir>
#include <QElapsedTimer>
#include <QtTest>
#include <functional>

#include "rrw/live_clock.hpp"

namespace rrw::test {

// Wall time times `factor`: with a large factor the pacer is always behind, so the rig runs flat
// out (giving the lag up each tick) instead of at real time.
class FastLiveClock final : public LiveClock {
 public:
  explicit FastLiveClock(double factor) : factor_(factor) {}
  double seconds() const override { return factor_ * base_.seconds(); }

 private:
  SteadyLiveClock base_;
  double factor_;
};

// Processes events until `cond` holds; false after `timeout_ms`.
inline bool waitFor(const std::function<bool()>& cond, int timeout_ms) {
  QElapsedTimer t;
  t.start();
  while (!cond()) {
    if (t.elapsed() > timeout_ms) return false;
    QTest::qWait(10);
  }
  return true;
}

inline QString artifactPath(const QString& name) {
  const QString dir = qEnvironmentVariable("RRW_TEST_ARTIFACTS", QDir::tempPath());
  QDir().mkpath(dir);
  return dir + QLatin1Char('/') + name;
}

}  // namespace rrw::test
