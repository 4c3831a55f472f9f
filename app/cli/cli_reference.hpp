// The CLI's reference, generated from its own definitions (the CLI11 options every subcommand
// registers), so that neither can fall behind the other: the man page's option sections and the
// bash completion script. The build runs `rollerrig-cli --generate-man-sections` and
// `--generate-bash-completion` (hidden options) and installs what they print.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "cli_common.hpp"  // the shared option groups

namespace rrw::cli {

// roff: the COMMON OPTIONS, NONLINEAR MODEL OPTIONS, RECORDING OPTIONS and SUBCOMMANDS sections
// of rollerrig-cli(1) (packaging/rollerrig-cli.1.in holds the rest of the page).
std::string manPageSections(const CLI::App& app);

// A bash completion script for rollerrig-cli: subcommands, each one's options, the values of
// options with a fixed set of them, and file names where a file is wanted.
std::string bashCompletion(const CLI::App& app);

}  // namespace rrw::cli
