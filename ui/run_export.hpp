// Exporting a run: its samples as CSV and the parameter set it ran with as JSON, side by side.
#pragma once

#include <QString>

#include "rrw/units.hpp"

namespace rrw::ui {

struct RunRecord;

// Writes `<base>.csv` and `<base>.parameters.json` (both atomically, through core); `base` may
// end in ".csv". Returns the two paths written. Throws InputError if a file cannot be written.
QStringList exportRun(const RunRecord& run, const QString& base, UnitSystem units);

}  // namespace rrw::ui
