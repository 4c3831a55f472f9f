#include "run_export.hpp"

#include <sstream>

#include "rrw/csv_export.hpp"
#include "rrw/parameter_file.hpp"
#include "run_store.hpp"

namespace rrw::ui {

QStringList exportRun(const RunRecord& run, const TimeHistory& samples, const QString& base,
                      UnitSystem units) {
  QString stem = base;
  if (stem.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive)) stem.chop(4);
  const QString csvPath = stem + QStringLiteral(".csv");
  const QString jsonPath = stem + QStringLiteral(".parameters.json");
  std::ostringstream csv;
  writeTimeHistoryCsv(csv, samples, units);
  writeFileAtomically(csvPath.toStdString(), csv.str());
  saveParameterFile(jsonPath.toStdString(), run.request.parameters, units);
  return {csvPath, jsonPath};
}

}  // namespace rrw::ui
