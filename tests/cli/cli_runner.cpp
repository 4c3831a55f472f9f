#include "cli_runner.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace rrw::test {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const char* purpose) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir =
      fs::temp_directory_path() / (std::string("rrw-cli-") + info->test_suite_name() + "-" +
                                   info->name() + "-" + purpose + "-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

CliResult runCommand(const std::string& command) {
  const fs::path dir = scratch("stdio");
  const std::string cmd =
      command + " >" + (dir / "out").string() + " 2>" + (dir / "err").string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out"), slurp(dir / "err")};
  fs::remove_all(dir);
  return r;
}

CliResult cli(const std::string& args) {
  return runCommand(std::string(RRW_CLI_PATH) + " " + args);
}

nlohmann::json json(const CliResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

}  // namespace rrw::test
