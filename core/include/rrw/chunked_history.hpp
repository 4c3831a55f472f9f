// A time history kept as the chunks it arrived in, shared rather than copied.
//
// A run streams in chunks (tens of thousands of samples each), and a view that follows it would
// otherwise copy each chunk into one flat vector of its own. At a million samples that vector is
// 56 MB, reallocated (copied, and on first touch page-faulted) every time it doubles: 100-180 ms
// on the GUI thread at a time on the project's VM. The chunks here are the run store's own,
// immutable once stored, so following a run costs nothing per sample.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "rrw/state.hpp"

namespace rrw {

class ChunkedHistory {
 public:
  ChunkedHistory() = default;
  explicit ChunkedHistory(std::shared_ptr<const TimeHistory> whole);

  // Adds a chunk whose samples come after the last one's (an empty or null chunk is ignored).
  void append(std::shared_ptr<const TimeHistory> chunk);
  // Copies `samples` into a chunk of their own.
  void append(std::span<const Sample> samples);

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  std::size_t chunkCount() const { return chunks_.size(); }
  // The newest chunk (null when empty).
  std::shared_ptr<const TimeHistory> lastChunk() const {
    return chunks_.empty() ? nullptr : chunks_.back();
  }
  // Sample i of the joined history (i < size()).
  const Sample& operator[](std::size_t i) const;
  const Sample& front() const { return chunks_.front()->front(); }
  const Sample& back() const { return chunks_.back()->back(); }
  // First and last sample times (0, 0 when empty), as rrw::startTime / endTime.
  double startTime() const;
  double endTime() const;
  // As rrw::stateAt on the joined history: linear between the samples around t, clamped to the
  // ends, zero when empty (also across the seam between two chunks).
  State stateAt(double t) const;
  TimeHistory joined() const;

 private:
  std::vector<std::shared_ptr<const TimeHistory>> chunks_;
  std::vector<std::size_t> ends_;  // samples in chunks 0..k together
  std::size_t size_ = 0;
};

}  // namespace rrw
