// The pieces both time plots (truck panels, wheel panels) build their long-run envelopes from:
// the value range of a trace, and one time bucket's min and max, flushed in time order so a
// decimated trace keeps its extremes where they happened.
#pragma once

#include <QVector>
#include <algorithm>
#include <limits>

namespace rrw::ui::envelope {

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

struct Bucket {
  long long index = -1;
  double tMin = 0, vMin = 0, tMax = 0, vMax = 0;
  void start(long long i, double t, double v) {
    index = i;
    tMin = tMax = t;
    vMin = vMax = v;
  }
  void add(double t, double v) {
    if (v < vMin) {
      vMin = v;
      tMin = t;
    }
    if (v > vMax) {
      vMax = v;
      tMax = t;
    }
  }
  void flushTo(QVector<double>& keys, QVector<double>& values) const {
    if (index < 0) return;
    const bool minFirst = tMin <= tMax;
    keys << (minFirst ? tMin : tMax) << (minFirst ? tMax : tMin);
    values << (minFirst ? vMin : vMax) << (minFirst ? vMax : vMin);
  }
};

}  // namespace rrw::ui::envelope
