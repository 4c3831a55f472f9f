// A run asked for on the GUI's command line (--run, --speed, --duration, --cursor): parsed into a
// value, then started once the window is shown. The docs' screenshots of runs are taken this way,
// and a teacher can open the window already running a demo.
#pragma once

#include <QString>
#include <functional>
#include <optional>

#include "model/run_request.hpp"

namespace rrw::ui {

class MainWindow;

struct StartupRun {
  ModelKind model = ModelKind::Linear;
  std::optional<double> speed;  // m/s; the run panel's value when absent
  std::optional<double> duration;  // s
  std::optional<double> cursor;  // s: where the time cursor goes when the run has finished
};

struct StartupRunParse {
  std::optional<StartupRun> run;  // empty when the arguments are not admissible
  QString error;  // names the option and the value
};

// speedFtPerS, duration and cursor may be empty (not given). The speed is in ft/s, the unit of
// the thesis's tables, whatever units the window shows.
StartupRunParse parseStartupRun(const QString& model, const QString& speedFtPerS,
                                const QString& duration, const QString& cursor);

// Sets the run panel, submits the run with the window's parameters and calls `finished` once the
// run has finished (after moving the time cursor), with true when it completed and false (after a
// message on stderr) when it failed or was cancelled. False, with a message on stderr, when the
// run is rejected.
bool startStartupRun(MainWindow& window, const StartupRun& run,
                     std::function<void(bool completed)> finished);

}  // namespace rrw::ui
