// Exporting a run: its samples as CSV and the parameter set it ran with as JSON, side by side.
#pragma once

#include <QString>

#include "model/wheel_sample.hpp"
#include "rrw/state.hpp"
#include "rrw/units.hpp"

namespace rrw::ui {

struct RunRecord;

// Writes `<base>.csv` (the samples) and `<base>.parameters.json` (the run's parameter set), both
// atomically through core; `base` may end in ".csv". With `wheels` (one per sample, as a
// nonlinear run with diagnostics streams them) each row also carries the wheel columns of
// writeWheelCsvHeader. Returns the two paths written. Throws InputError if a file cannot be
// written.
QStringList exportRun(const RunRecord& run, const TimeHistory& samples, const QString& base,
                      UnitSystem units, const WheelHistory& wheels = {});

// The CSV text exportRun writes: core's time-history CSV, or with wheel values the same state
// columns followed by the wheel columns. Throws InputError when `wheels` does not match the
// samples one for one.
std::string runCsv(const TimeHistory& samples, const WheelHistory& wheels, UnitSystem units);

}  // namespace rrw::ui
