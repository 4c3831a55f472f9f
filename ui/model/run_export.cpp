#include "model/run_export.hpp"

#include <iomanip>
#include <sstream>
#include <string>

#include "model/run_store.hpp"
#include "rrw/atomic_file.hpp"
#include "rrw/parameter_file.hpp"
#include "rrw/time_history_csv.hpp"

namespace rrw::ui {

std::string runCsv(const TimeHistory& samples, const WheelHistory& wheels, UnitSystem units) {
  std::ostringstream csv;
  if (wheels.empty()) {
    writeTimeHistoryCsv(csv, samples, units);
    return csv.str();
  }
  if (wheels.size() != samples.size())
    throw InputError("run export: " + std::to_string(wheels.size()) + " wheel rows for " +
                     std::to_string(samples.size()) + " samples");
  // The state columns as core's writeTimeHistoryCsv writes them (its header, precision and
  // units); core's nonlinear writer needs every diagnostic, the run keeps only the plotted ones.
  csv << timeHistoryCsvHeader(units);
  writeWheelCsvHeader(csv, units);
  csv << '\n' << std::setprecision(10);
  std::string row;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    row.clear();
    appendTimeHistoryRow(row, samples[i].t, samples[i].q, units);
    csv << row;
    writeWheelCsvValues(csv, wheels[i], units);
    csv << '\n';
  }
  return csv.str();
}

QStringList exportRun(const RunRecord& run, const TimeHistory& samples, const QString& base,
                      UnitSystem units, const WheelHistory& wheels) {
  QString stem = base;
  if (stem.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive)) stem.chop(4);
  const QString csvPath = stem + QStringLiteral(".csv");
  const QString jsonPath = stem + QStringLiteral(".parameters.json");
  writeFileAtomically(csvPath.toStdString(), runCsv(samples, wheels, units));
  saveParameterFile(jsonPath.toStdString(), run.request.parameters, units);
  return {csvPath, jsonPath};
}

}  // namespace rrw::ui
