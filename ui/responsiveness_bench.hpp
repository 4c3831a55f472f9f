// `rollerrig --bench-responsiveness`: how long the GUI event loop stalls while a long run streams
// into the plots and a what-if slider is dragged, measured with a 1 ms timer and QElapsedTimer.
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
