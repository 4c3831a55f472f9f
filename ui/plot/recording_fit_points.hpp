// The decaying-sinusoid fits on the root-locus panel's damping-ratio-vs-speed and
// natural-frequency-vs-speed plots, beside the thesis's Table 2 and 6 points, each with its 95%
// confidence interval as an error bar: recordings' fits as filled diamonds, simulated runs' fits
// as open ones (the same colour: both are fits; the fill says measured). Plain-Qt interface.
#pragma once

#include <QColor>
#include <QList>
#include <memory>

#include "rrw/units.hpp"

namespace rrw::ui {

class RootLocusPlot;

struct RecordingFitPoint {
  double speed = 0;  // m/s
  double zeta = 0, zetaHalfWidth = 0;  // the 95% interval is value +- half width
  double wn = 0, wnHalfWidth = 0;  // rad/s
  bool simulated = false;  // a run's fit, not a recording's
};

// The points' colour (tests look for it): a purple no run, table or speed colour uses.
QColor recordingFitColour();

class RecordingFitPoints {
 public:
  explicit RecordingFitPoints(RootLocusPlot& plot);
  ~RecordingFitPoints();
  RecordingFitPoints(const RecordingFitPoints&) = delete;
  RecordingFitPoints& operator=(const RecordingFitPoints&) = delete;

  // Replaces the points; widens the speed panels' value axes to show them.
  void setPoints(const QList<RecordingFitPoint>& points, UnitSystem units);
  int pointCount() const;  // recordings' points
  int simulatedPointCount() const;  // runs' points

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace rrw::ui
