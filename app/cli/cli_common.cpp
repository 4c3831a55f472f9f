#include "cli_common.hpp"

#include <cmath>
#include <iostream>

#include "rrw/atomic_file.hpp"
#include "rrw/parameter_file.hpp"
#include "rrw/presets.hpp"

namespace rrw::cli {

UnitSystem CommonOptions::unitSystem() const {
  return units == "si" ? UnitSystem::SI : UnitSystem::Imperial;
}

ParameterSet CommonOptions::resolveParameters() const {
  ParameterSet set;
  UnitSystem setUnits = UnitSystem::Imperial;  // presets are stated in the thesis's units
  if (!params_file.empty()) {
    // --set values are in the units the file is written in.
    set = loadParameterFile(params_file, &setUnits);
  } else {
    auto found = findPreset(preset);
    if (!found) {
      std::string names;
      for (const auto& p : presets()) names += std::string(names.empty() ? "" : ", ") += p.name;
      throw InputError("--preset: unknown preset '" + preset + "' (known: " + names + ")");
    }
    set = *found;
  }
  for (const auto& a : assignments) applyAssignment(set.values, a, setUnits);
  if (!assignments.empty()) set.name += " (modified by --set)";
  return set;
}

double CommonOptions::speedToSi(double value, const std::string& option) const {
  if (!std::isfinite(value) || value <= 0)
    throw InputError(option + ": speed must be a finite number greater than zero (got " +
                     std::to_string(value) + ")");
  return toSi(value, Dimension::Speed, unitSystem());
}

double CommonOptions::speedFromSi(double si) const {
  return fromSi(si, Dimension::Speed, unitSystem());
}

double CommonOptions::lengthToSi(double value) const {
  return toSi(value, Dimension::Length, unitSystem());
}

void addCommonOptions(CLI::App& cmd, CommonOptions& o) {
  auto* g = "Parameter set and output";
  cmd.add_option("--preset", o.preset, "Built-in parameter set (see 'params --list-presets')")
      ->group(g)
      ->capture_default_str();
  cmd.add_option("--params", o.params_file, "Parameter file (JSON) instead of a preset")
      ->group(g)
      ->check(CLI::ExistingFile);
  cmd.add_option("--set", o.assignments,
                 "Override a parameter: key=value, in the units of the file or preset "
                 "(repeatable)")
      ->group(g)
      ->take_all()
      ->allow_extra_args(false);
  cmd.add_option("--units", o.units, "Units of speeds given and of results printed")
      ->group(g)
      ->check(CLI::IsMember({"imperial", "si"}))
      ->capture_default_str();
  cmd.add_flag("--json", o.json, "Machine-readable JSON on stdout")->group(g);
  cmd.add_option("--csv", o.csv, "Write results as CSV to this file ('-' for stdout)")->group(g);
}

void writeCsvTarget(const std::string& target, const std::string& text) {
  if (target == "-") {
    std::cout << text;
    return;
  }
  writeFileAtomically(target, text);
}

void printJson(const nlohmann::ordered_json& j) { std::cout << j.dump(2) << '\n'; }

}  // namespace rrw::cli
