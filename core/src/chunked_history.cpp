#include "rrw/chunked_history.hpp"

#include <algorithm>

namespace rrw {

ChunkedHistory::ChunkedHistory(std::shared_ptr<const TimeHistory> whole) {
  append(std::move(whole));
}

void ChunkedHistory::append(std::shared_ptr<const TimeHistory> chunk) {
  if (!chunk || chunk->empty()) return;
  size_ += chunk->size();
  chunks_.push_back(std::move(chunk));
  ends_.push_back(size_);
}

void ChunkedHistory::append(std::span<const Sample> samples) {
  if (samples.empty()) return;
  append(std::make_shared<const TimeHistory>(samples.begin(), samples.end()));
}

const Sample& ChunkedHistory::operator[](std::size_t i) const {
  const auto k =
      static_cast<std::size_t>(std::upper_bound(ends_.begin(), ends_.end(), i) - ends_.begin());
  const std::size_t first = k == 0 ? 0 : ends_[k - 1];
  return (*chunks_[k])[i - first];
}

double ChunkedHistory::startTime() const { return empty() ? 0.0 : front().t; }
double ChunkedHistory::endTime() const { return empty() ? 0.0 : back().t; }

State ChunkedHistory::stateAt(double t) const {
  if (empty()) return State::Zero();
  if (t <= front().t) return front().q;
  if (t >= back().t) return back().q;
  // The first sample after t (there is one: t < back().t), by bisection over the joined
  // indices. (Not std::ranges::partition_point over std::views::iota: clang 14 cannot compile
  // libstdc++ 12's ranges, and the fuzz build uses clang.)
  std::size_t lo = 0, hi = size_;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if ((*this)[mid].t <= t)
      lo = mid + 1;
    else
      hi = mid;
  }
  const std::size_t after = lo;
  const Sample& b = (*this)[after - 1];
  const Sample& a = (*this)[after];
  const double span = a.t - b.t;
  if (span <= 0) return b.q;
  const double w = (t - b.t) / span;
  return (1 - w) * b.q + w * a.q;
}

TimeHistory ChunkedHistory::joined() const {
  TimeHistory out;
  out.reserve(size_);
  for (const auto& c : chunks_) out.insert(out.end(), c->begin(), c->end());
  return out;
}

}  // namespace rrw
