// `rollerrig --bench-responsiveness`: how long the GUI event loop stalls while a 12 s real-time
// nonlinear run with its wheel panels, then a 1e6-sample linear run, stream into the plots and a
// what-if slider is dragged, measured with a 1 ms timer and QElapsedTimer.
#pragma once

#include <QtGlobal>

namespace rrw::ui {

class MainWindow;

struct ResponsivenessGoals {
  double p99StallMs = 16;
  double maxStallMs = 50;
  double startupMs = 1000;
};

// Prints the figures to stdout; returns 0 when every goal is met, 1 otherwise.
int runResponsivenessBench(MainWindow& window, qint64 startupMs,
                           const ResponsivenessGoals& goals = {});

}  // namespace rrw::ui
