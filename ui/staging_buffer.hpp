// The worker's bounded staging buffer: the producer appends under a short lock, the UI takes
// everything in one swap. When the UI falls behind the producer waits (back-pressure) instead of
// growing memory; a cancel wakes every wait at once so it is never held up by a full buffer.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>

#include "rrw/state.hpp"

namespace rrw::ui {

class StagingBuffer {
 public:
  explicit StagingBuffer(std::size_t capacity) : capacity_(capacity) {}

  enum class Push { Stored, StoredFirst, Cancelled };
  // Appends one sample, waiting while the buffer is full. StoredFirst means the buffer was
  // empty since the last take: the one moment the consumer needs a "new data" notification.
  Push push(const Sample& s);
  // Waits until `deadline` unless cancelled first; false when cancelled (the producer paces).
  bool sleepUntil(std::chrono::steady_clock::time_point deadline);
  // Everything staged, moved out whole (the producer refills a fresh vector).
  TimeHistory takeAll();

  void cancel();
  void reset();  // clears the data and the cancel flag, for the next run
  bool cancelled() const;

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  TimeHistory staged_;
  bool notified_ = false;
  bool cancelled_ = false;
};

}  // namespace rrw::ui
