#include "staging_buffer.hpp"

namespace rrw::ui {

StagingBuffer::Push StagingBuffer::push(const Sample& s) {
  std::unique_lock lock(mutex_);
  wake_.wait(lock, [this] { return cancelled_ || staged_.size() < capacity_; });
  if (cancelled_) return Push::Cancelled;
  staged_.push_back(s);
  if (notified_) return Push::Stored;
  notified_ = true;
  return Push::StoredFirst;
}

bool StagingBuffer::sleepUntil(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock lock(mutex_);
  return !wake_.wait_until(lock, deadline, [this] { return cancelled_; });
}

TimeHistory StagingBuffer::takeAll() {
  TimeHistory taken;
  {
    std::lock_guard lock(mutex_);
    taken.swap(staged_);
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
  notified_ = false;
  cancelled_ = false;
}

bool StagingBuffer::cancelled() const {
  std::lock_guard lock(mutex_);
  return cancelled_;
}

}  // namespace rrw::ui
