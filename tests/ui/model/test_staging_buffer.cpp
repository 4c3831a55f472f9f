// The run worker's hand-off to the GUI (model/staging_buffer.hpp) under contention: a producer
// thread pushes while the consumer drains, as the worker and the GUI thread do. Nothing may be
// lost, duplicated or reordered, a drain never holds more than the capacity, the "new data"
// notification (StoredFirst) comes exactly once per drained chunk, and a cancel frees a producer
// waiting on a full buffer. Also the ThreadSanitizer target (docs/reliability.md).
#include <QTest>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <future>
#include <thread>
#include <vector>

#include "model/staging_buffer.hpp"

using namespace rrw;
using ui::StagingBuffer;

namespace {

Sample sampleNumber(std::size_t i) {
  Sample s;
  s.t = static_cast<double>(i);
  s.q[0] = static_cast<double>(i);
  s.q[5] = -static_cast<double>(i);
  return s;
}

ui::WheelSample wheelNumber(std::size_t i) {
  ui::WheelSample w;
  w.t = static_cast<double>(i);
  return w;
}

// Pushes `n` numbered samples (with wheel values when `wheels`) against a draining consumer and
// checks what the consumer got.
void pushAndDrain(std::size_t capacity, std::size_t n, bool wheels) {
  StagingBuffer buffer(capacity);
  std::vector<std::size_t> storedFirst;  // the producer's: indices whose push said StoredFirst
  std::thread producer([&] {
    for (std::size_t i = 0; i < n; ++i) {
      const auto r =
          wheels ? buffer.push(sampleNumber(i), wheelNumber(i)) : buffer.push(sampleNumber(i));
      if (r == StagingBuffer::Push::StoredFirst) storedFirst.push_back(i);
      if (r == StagingBuffer::Push::Cancelled) return;
    }
  });
  std::vector<std::size_t> chunkStarts;
  std::size_t next = 0, largest = 0, emptyTakes = 0;
  bool ok = true;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (next < n && std::chrono::steady_clock::now() < deadline) {
    const ui::StagedChunk c = buffer.takeAll();
    if (c.samples.empty()) {
      ++emptyTakes;
      std::this_thread::yield();
      continue;
    }
    chunkStarts.push_back(next);
    largest = std::max(largest, c.samples.size());
    if (c.wheels.size() != (wheels ? c.samples.size() : 0)) ok = false;
    for (std::size_t k = 0; k < c.samples.size() && ok; ++k, ++next) {
      const Sample& s = c.samples[k];
      if (s.t != static_cast<double>(next) || s.q[0] != s.t || s.q[5] != -s.t) ok = false;
      if (wheels && c.wheels[k].t != s.t) ok = false;
      if (!ok) qWarning("sample %zu of a chunk is t = %g, expected %zu", k, s.t, next);
    }
    if (!ok) break;
  }
  if (!ok || next < n) buffer.cancel();  // free the producer before the join
  producer.join();
  QVERIFY(ok);
  QCOMPARE(next, n);
  QVERIFY(buffer.takeAll().samples.empty());  // nothing duplicated after the last
  QVERIFY2(largest <= capacity, qPrintable(QString("a drain of %1").arg(largest)));
  QCOMPARE(storedFirst, chunkStarts);
  qInfo("capacity %zu: %zu samples in %zu chunks (largest %zu), %zu empty drains", capacity, n,
        chunkStarts.size(), largest, emptyTakes);
}

}  // namespace

class TestStagingBuffer : public QObject {
  Q_OBJECT

 private slots:
  void producerAndConsumerAgreeSampleForSample() { pushAndDrain(64, 100000, false); }
  void withWheelValues() { pushAndDrain(64, 50000, true); }
  // A capacity of one: the producer waits on almost every push (back-pressure).
  void aFullBufferMakesTheProducerWait() { pushAndDrain(1, 20000, false); }

  void cancelFreesAProducerWaitingOnAFullBuffer() {
    StagingBuffer buffer(2);
    QCOMPARE(buffer.push(sampleNumber(0)), StagingBuffer::Push::StoredFirst);
    QCOMPARE(buffer.push(sampleNumber(1)), StagingBuffer::Push::Stored);
    std::atomic<bool> started{false};
    auto blocked = std::async(std::launch::async, [&] {
      started = true;
      return buffer.push(sampleNumber(2));
    });
    while (!started) std::this_thread::yield();
    QCOMPARE(blocked.wait_for(std::chrono::milliseconds(50)), std::future_status::timeout);
    buffer.cancel();
    QCOMPARE(blocked.wait_for(std::chrono::seconds(10)), std::future_status::ready);
    QCOMPARE(blocked.get(), StagingBuffer::Push::Cancelled);
    QVERIFY(!buffer.sleepUntil(std::chrono::steady_clock::now() + std::chrono::hours(1)));
    QCOMPARE(buffer.takeAll().samples.size(), std::size_t{2});  // the two stored, not the third
    buffer.reset();
    QVERIFY(!buffer.cancelled());
    QCOMPARE(buffer.push(sampleNumber(3)), StagingBuffer::Push::StoredFirst);
  }
};

QTEST_APPLESS_MAIN(TestStagingBuffer)
#include "test_staging_buffer.moc"
