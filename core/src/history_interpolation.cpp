#include "rrw/history_interpolation.hpp"

#include <algorithm>

namespace rrw {

State stateAt(const TimeHistory& h, double t) {
  if (h.empty()) return State::Zero();
  if (t <= h.front().t) return h.front().q;
  if (t >= h.back().t) return h.back().q;
  const auto after = std::upper_bound(h.begin(), h.end(), t,
                                      [](double time, const Sample& s) { return time < s.t; });
  const auto before = after - 1;
  const double span = after->t - before->t;
  if (span <= 0) return before->q;
  const double w = (t - before->t) / span;
  return (1 - w) * before->q + w * after->q;
}

double startTime(const TimeHistory& h) { return h.empty() ? 0.0 : h.front().t; }
double endTime(const TimeHistory& h) { return h.empty() ? 0.0 : h.back().t; }

}  // namespace rrw
