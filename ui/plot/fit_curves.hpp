// Fitted decaying sinusoids drawn over the time-history panels, dashed in the fit colour
// (recordingFitColour()), one per source and channel: a recording's follows its time shift, a
// run's sits on the run's clock. Plain-Qt interface.
#pragma once

#include <memory>
#include <vector>

#include "rrw/recording_data.hpp"
#include "rrw/units.hpp"

namespace rrw::ui {

class TimeHistoryPlot;

class FitCurves {
 public:
  explicit FitCurves(TimeHistoryPlot& plot, UnitSystem units);
  ~FitCurves();
  FitCurves(const FitCurves&) = delete;
  FitCurves& operator=(const FitCurves&) = delete;

  // `source` is the caller's key for what was fitted (any int); the curve's times are on the
  // source's own clock, drawn at t + shift; values SI. Replaces an earlier curve of the pair.
  void set(int source, Channel channel, std::vector<double> t, std::vector<double> value,
           double shift, bool visible);
  void setShift(int source, double shift);  // every channel of the source
  void setVisible(int source, bool visible);
  void remove(int source);  // every channel of the source
  void remove(int source, Channel channel);
  void setUnits(UnitSystem units);
  // Points drawn for the pair (0 when none), for tests.
  int pointCount(int source, Channel channel) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace rrw::ui
