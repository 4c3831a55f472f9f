#include "model/staging_buffer.hpp"

namespace rrw::ui {

StagingBuffer::Push StagingBuffer::push(const Sample& s) {
  std::unique_lock lock(mutex_);
  return pushLocked(lock, s, nullptr);
}

StagingBuffer::Push StagingBuffer::push(const Sample& s, const WheelSample& w) {
  std::unique_lock lock(mutex_);
  return pushLocked(lock, s, &w);
}

StagingBuffer::Push StagingBuffer::pushLocked(std::unique_lock<std::mutex>& lock, const Sample& s,
                                              const WheelSample* w) {
  wake_.wait(lock, [this] { return cancelled_ || staged_.size() < capacity_; });
  if (cancelled_) return Push::Cancelled;
  staged_.push_back(s);
  if (w) stagedWheels_.push_back(*w);
  if (notified_) return Push::Stored;
  notified_ = true;
  return Push::StoredFirst;
}

bool StagingBuffer::sleepUntil(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock lock(mutex_);
  return !wake_.wait_until(lock, deadline, [this] { return cancelled_; });
}

StagedChunk StagingBuffer::takeAll() {
  StagedChunk taken;
  {
    std::lock_guard lock(mutex_);
    taken.samples.swap(staged_);
    taken.wheels.swap(stagedWheels_);
    notified_ = false;
  }
  wake_.notify_all();
  return taken;
}

void StagingBuffer::cancel() {
  {
    std::lock_guard lock(mutex_);
    cancelled_ = true;
  }
  wake_.notify_all();
}

void StagingBuffer::reset() {
  std::lock_guard lock(mutex_);
  staged_.clear();
  stagedWheels_.clear();
  notified_ = false;
  cancelled_ = false;
}

bool StagingBuffer::cancelled() const {
  std::lock_guard lock(mutex_);
  return cancelled_;
}

}  // namespace rrw::ui
