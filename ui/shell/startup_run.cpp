#include "shell/startup_run.hpp"

#include <QObject>
#include <cmath>
#include <cstdio>
#include <memory>

#include "model/run_store.hpp"
#include "rrw/units.hpp"
#include "runs/run_panel.hpp"
#include "shell/main_window.hpp"

namespace rrw::ui {

namespace {
// A finite number > 0 (or >= 0 when zeroAllowed); nothing otherwise.
std::optional<double> positiveNumber(const QString& text, bool zeroAllowed) {
  bool ok = false;
  const double v = text.toDouble(&ok);
  if (!ok || !std::isfinite(v) || v < 0 || (v == 0 && !zeroAllowed)) return std::nullopt;
  return v;
}
}  // namespace

StartupRunParse parseStartupRun(const QString& model, const QString& speedFtPerS,
                                const QString& duration, const QString& cursor) {
  StartupRunParse out;
  StartupRun run;
  const QString m = model.trimmed().toLower();
  if (m == QLatin1String("linear")) {
    run.model = ModelKind::Linear;
  } else if (m == QLatin1String("nonlinear")) {
    run.model = ModelKind::Nonlinear;
  } else {
    out.error = QStringLiteral("--run: '%1' is not a model; use linear or nonlinear").arg(model);
    return out;
  }
  if (!speedFtPerS.isEmpty()) {
    auto v = positiveNumber(speedFtPerS, false);
    if (!v) {
      out.error =
          QStringLiteral("--speed: '%1' is not a speed in ft/s greater than zero").arg(speedFtPerS);
      return out;
    }
    run.speed = *v * kMetresPerFoot;
  }
  if (!duration.isEmpty()) {
    auto v = positiveNumber(duration, false);
    if (!v) {
      out.error = QStringLiteral("--duration: '%1' is not a number of seconds greater than zero")
                      .arg(duration);
      return out;
    }
    run.duration = *v;
  }
  if (!cursor.isEmpty()) {
    auto v = positiveNumber(cursor, true);
    if (!v) {
      out.error = QStringLiteral("--cursor: '%1' is not a time in seconds >= 0").arg(cursor);
      return out;
    }
    run.cursor = *v;
  }
  out.run = run;
  return out;
}

bool startStartupRun(MainWindow& window, const StartupRun& run,
                     std::function<void(bool completed)> finished) {
  RunPanel* panel = window.runPanel();
  panel->setModel(run.model);
  if (run.speed) panel->setSpeed(*run.speed);
  if (run.duration) panel->setDuration(*run.duration);
  panel->setPace(0);  // as fast as the machine goes: the picture is of the finished run
  const int id = window.startRun();
  if (id == 0) {
    std::fprintf(stderr, "rollerrig: the --run was rejected\n");
    return false;
  }
  auto connection = std::make_shared<QMetaObject::Connection>();
  *connection = QObject::connect(
      &window, &MainWindow::runFinished, &window,
      [&window, id, cursor = run.cursor, finished = std::move(finished), connection](int done) {
        if (done != id) return;
        QObject::disconnect(*connection);
        const RunRecord* record = window.runStore().find(id);
        const bool completed = record != nullptr && record->status == RunStatus::Completed;
        if (!completed) {
          std::fprintf(stderr, "rollerrig: the --run %s%s%s\n",
                       record != nullptr && record->status == RunStatus::Cancelled ? "was cancelled"
                                                                                   : "failed",
                       record != nullptr && !record->message.isEmpty() ? ": " : "",
                       record != nullptr ? qPrintable(record->message) : "");
        }
        if (cursor) {
          // As a click on a plot does: the plots take the cursor, the other views (3D) follow.
          window.setTimeCursor(*cursor);
          emit window.timeCursorMoved(*cursor);
        }
        finished(completed);
      });
  return true;
}

}  // namespace rrw::ui
