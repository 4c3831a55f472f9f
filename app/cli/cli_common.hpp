// Options shared by every rollerrig-cli subcommand, and how they resolve to core inputs.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rrw/parameters.hpp"
#include "rrw/units.hpp"

namespace rrw::cli {

struct CommonOptions {
  std::string preset = "vt-1989";
  std::string params_file;
  std::vector<std::string> assignments;  // --set key=value, in the file's or preset's units
  std::string units = "imperial";  // of speeds given and results printed
  bool json = false;
  std::string csv;  // file to write, "-" for stdout

  UnitSystem unitSystem() const;
  // The preset or file, with every --set applied. Throws InputError.
  ParameterSet resolveParameters() const;
  // A speed given on the command line (in --units) to m/s; throws InputError naming `option`.
  double speedToSi(double value, const std::string& option) const;
  double speedFromSi(double si) const;
  double lengthToSi(double value) const;
};

// Adds --preset, --params, --set, --units, --json and --csv to `cmd`.
void addCommonOptions(CLI::App& cmd, CommonOptions& o);

// Writes `text` to the --csv target ("-" = stdout) atomically; throws InputError.
void writeCsvTarget(const std::string& target, const std::string& text);

void printJson(const nlohmann::ordered_json& j);

void registerParamsCommand(CLI::App& app, int& exitCode);
void registerEigCommands(CLI::App& app, int& exitCode);
void registerCriticalCommand(CLI::App& app, int& exitCode);
void registerSimulateCommand(CLI::App& app, int& exitCode);
void registerFitCommand(CLI::App& app, int& exitCode);
void registerConvertCommand(CLI::App& app, int& exitCode);
void registerSynthRecordingCommand(CLI::App& app, int& exitCode);

// Runs `body`, turning InputError (and any std::exception) into a message on stderr and a
// non-zero exit code.
template <class F>
void guarded(int& exitCode, F&& body) {
  try {
    body();
  } catch (const InputError& e) {
    std::fprintf(stderr, "rollerrig-cli: error: %s\n", e.what());
    exitCode = 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rollerrig-cli: internal error: %s\n", e.what());
    exitCode = 3;
  }
}

}  // namespace rrw::cli
