// Exporting a run: its samples as CSV and the parameter set it ran with as JSON, side by side.
#pragma once

#include <QString>

#include "rrw/state.hpp"
#include "rrw/units.hpp"

namespace rrw::ui {

struct RunRecord;

// Writes `<base>.csv` (the samples) and `<base>.parameters.json` (the run's parameter set), both
// atomically through core; `base` may end in ".csv". Returns the two paths written. Throws
// InputError if a file cannot be written.
QStringList exportRun(const RunRecord& run, const TimeHistory& samples, const QString& base,
                      UnitSystem units);

}  // namespace rrw::ui
