// rollerrig-cli: the command-line front end of the Roller Rig Workbench core, for scripted
// studies and for tests. Every number it prints comes from rrw_core, the same code the GUI runs.
#include <CLI/CLI.hpp>

#include "cli_common.hpp"
#include "cli_nonlinear.hpp"
#include "rrw/about.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Roller Rig Workbench command line: linear and nonlinear lateral dynamics of the 1/5-scale "
      "three-piece freight truck on the Virginia Tech roller rig (thesis, 1989)."};
  app.require_subcommand(1);
  std::string version = rrw::versionText("rollerrig-cli", RRW_VERSION);
  version.pop_back();  // CLI11 ends the text with a newline itself
  app.set_version_flag("--version", version);
  int exitCode = 0;
  rrw::cli::registerParamsCommand(app, exitCode);
  rrw::cli::registerEigCommands(app, exitCode);
  rrw::cli::registerCriticalCommand(app, exitCode);
  rrw::cli::registerSimulateCommand(app, exitCode);
  rrw::cli::registerFitCommand(app, exitCode);
  rrw::cli::registerConvertCommand(app, exitCode);
  rrw::cli::registerSynthRecordingCommand(app, exitCode);
  rrw::cli::registerHuntingCommands(app, exitCode);
  rrw::cli::registerValidateCommand(app, exitCode);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return exitCode;
}
