// The QCustomPlot every plot of ui/plot draws on. QCustomPlot redraws the whole plot inside each
// resize event; one layout pass (a splitter moving, the wheel panels appearing, a dock floated)
// resizes a plot several times, and each redraw of the six wheel panels costs milliseconds, so
// the event loop stalled for 45-87 ms at the start of a nonlinear run (perf, 2026-12-17). Here a
// resize lays the plot out (cheap) and marks the picture stale; the next paint draws it
// once, at the final size.
#pragma once

#include <qcustomplot.h>

namespace rrw::ui {

class PlotCanvas : public QCustomPlot {
 public:
  using QCustomPlot::QCustomPlot;

 protected:
  void resizeEvent(QResizeEvent* event) override;
  void paintEvent(QPaintEvent* event) override;

 private:
  bool stale_ = false;
};

}  // namespace rrw::ui
