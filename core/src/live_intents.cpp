#include "rrw/live_intents.hpp"

#include <utility>

namespace rrw {

std::uint64_t IntentQueue::post(IntentAction action) {
  std::lock_guard lock(mutex_);
  const std::uint64_t seq = next_++;
  pending_.push_back(Intent{seq, std::move(action)});
  return seq;
}

std::vector<Intent> IntentQueue::takeAll() {
  std::vector<Intent> out;
  std::lock_guard lock(mutex_);
  out.swap(pending_);
  return out;
}

std::uint64_t IntentQueue::lastPosted() const {
  std::lock_guard lock(mutex_);
  return next_ - 1;
}

}  // namespace rrw
