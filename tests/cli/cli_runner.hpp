// Running the real rollerrig-cli from a test: exit code, stdout and stderr, as a script sees them.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace rrw::test {

struct CliResult {
  int exit_code;
  std::string out, err;
};

std::string slurp(const std::filesystem::path& p);
// A fresh directory named after the running test and `purpose`.
std::filesystem::path scratch(const char* purpose = "files");
// Runs a shell command with no standard input, capturing both output streams.
CliResult runCommand(const std::string& command);
// Runs the CLI under test with `args`.
CliResult cli(const std::string& args);
// The JSON a successful command printed (a test failure if it did not succeed).
nlohmann::json json(const CliResult& r);

}  // namespace rrw::test
