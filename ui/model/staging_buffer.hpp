// The worker's bounded staging buffer: the producer appends under a short lock, the UI takes
// everything in one swap. When the UI falls behind the producer waits (back-pressure) instead of
// growing memory; a cancel wakes every wait at once so it is never held up by a full buffer.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>

#include "model/wheel_sample.hpp"
#include "rrw/state.hpp"

namespace rrw::ui {

// What one drain takes: the samples, and for a nonlinear run with diagnostics the per-wheel
// values of the same instants (one per sample, in the same order; empty otherwise).
struct StagedChunk {
  TimeHistory samples;
  WheelHistory wheels;
};

class StagingBuffer {
 public:
  explicit StagingBuffer(std::size_t capacity) : capacity_(capacity) {}

  enum class Push { Stored, StoredFirst, Cancelled };
  // Appends one sample, waiting while the buffer is full. StoredFirst means the buffer was
  // empty since the last take: the one moment the consumer needs a "new data" notification.
  Push push(const Sample& s);
  // The same with the sample's wheel values, staged together (one capacity counts both).
  Push push(const Sample& s, const WheelSample& w);
  // Waits until `deadline` unless cancelled first; false when cancelled (the producer paces).
  bool sleepUntil(std::chrono::steady_clock::time_point deadline);
  // Everything staged, moved out whole (the producer refills fresh vectors).
  StagedChunk takeAll();

  void cancel();
  void reset();  // clears the data and the cancel flag, for the next run
  bool cancelled() const;

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  Push pushLocked(std::unique_lock<std::mutex>& lock, const Sample& s, const WheelSample* w);

  TimeHistory staged_;
  WheelHistory stagedWheels_;
  bool notified_ = false;
  bool cancelled_ = false;
};

}  // namespace rrw::ui
