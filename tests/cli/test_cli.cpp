// rollerrig-cli as scripts use it: the real binary, its exit codes, JSON and CSV.
#include <gtest/gtest.h>

#include "cli_runner.hpp"

#include <sys/wait.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fs = std::filesystem;
using rrw::test::cli;
using rrw::test::json;
using rrw::test::scratch;
using rrw::test::slurp;
using Result = rrw::test::CliResult;

TEST(Cli, EigAtTheThesisExampleSpeed) {
  const auto j = json(cli("eig --speed 19.85 --json"));
  EXPECT_NEAR(j["speed_ft_s"].get<double>(), 19.85, 1e-12);
  EXPECT_NEAR(j["speed_m_s"].get<double>(), 19.85 * 0.3048, 1e-12);
  ASSERT_EQ(j["modes"].size(), 6u);
  const auto& h = j["modes"][j["hunting_mode"].get<int>()];
  EXPECT_NEAR(h["zeta"].get<double>(), 0.077, 0.001);
  EXPECT_NEAR(h["wn_rad_s"].get<double>(), 11.38, 0.01 * 11.38);
  EXPECT_TRUE(h["shape"].contains("yaw"));
}

TEST(Cli, SiSpeedGivesTheSameModes) {
  const auto a = json(cli("eig --speed 19.85 --json"));
  const auto b = json(cli("eig --speed 6.05028 --units si --json"));
  EXPECT_NEAR(a["modes"][0]["re"].get<double>(), b["modes"][0]["re"].get<double>(), 1e-6);
}

TEST(Cli, CriticalSpeedOfTheThesisTruck) {
  const auto j = json(cli("critical --model linear --json"));
  EXPECT_NEAR(j["critical_speed_ft_s"].get<double>(), 41.0, 1.0);
  EXPECT_NEAR(j["critical_speed_m_s"].get<double>(),
              j["critical_speed_ft_s"].get<double>() * 0.3048, 1e-9);
  EXPECT_GT(j["frequency_rad_s"].get<double>(), 20.0);
  const auto none = json(cli("critical --from 1 --to 10 --json"));
  EXPECT_TRUE(none["critical_speed_ft_s"].is_null());
  EXPECT_TRUE(none["frequency_rad_s"].is_null());
}

TEST(Cli, SetOverridesAParameter) {
  const auto soft = json(cli("critical --set yaw_stiffness=0 --set warp_stiffness=227.6 --json"));
  EXPECT_NEAR(soft["critical_speed_ft_s"].get<double>(), 21.0, 1.0);
}

TEST(Cli, SimulateWritesTheCsvContract) {
  const fs::path dir = scratch();
  const auto csv = (dir / "run.csv").string();
  const Result r =
      cli("simulate --model linear --speed 19.85 --duration 1 --step 0.01 --csv " + csv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(csv);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header, "t,x,xdot,yaw,yawdot,warp,warpdot");
  EXPECT_EQ(first.substr(0, 8), "0,-0.011");
  int rows = 1;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 101);
  fs::remove_all(dir);
}

TEST(Cli, LocusCsvHeader) {
  const Result r = cli("locus --from 10 --to 40 --steps 4 --csv -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "speed,mode,re,im,zeta,wn");
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1 + 4 * 6);
}

TEST(Cli, ParamsListsPresetsAndValidatesFiles) {
  const auto list = json(cli("params --list-presets --json"));
  EXPECT_EQ(list.size(), 8u);
  const fs::path dir = scratch();
  const auto file = (dir / "p.json").string();
  ASSERT_EQ(cli("params --save " + file).exit_code, 0);
  EXPECT_EQ(cli("params --validate " + file).exit_code, 0);
  std::ofstream(file) << "{\"format\": 1";
  const Result bad = cli("params --validate " + file);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find(file), std::string::npos) << bad.err;
  fs::remove_all(dir);
}

TEST(Cli, ErrorsNameTheBadOptionKeyOrValue) {
  const Result zero = cli("eig --speed 0");
  EXPECT_NE(zero.exit_code, 0);
  EXPECT_NE(zero.err.find("--speed"), std::string::npos) << zero.err;
  const Result key = cli("eig --speed 10 --set springiness=3");
  EXPECT_NE(key.exit_code, 0);
  EXPECT_NE(key.err.find("springiness"), std::string::npos) << key.err;
  const Result value = cli("eig --speed 10 --set wheelset_mass=-1");
  EXPECT_NE(value.err.find("wheelset_mass"), std::string::npos) << value.err;
  const Result preset = cli("eig --speed 10 --preset nope");
  EXPECT_NE(preset.err.find("nope"), std::string::npos) << preset.err;
  const Result units = cli("eig --speed 10 --units cubits");
  EXPECT_NE(units.exit_code, 0);
  EXPECT_NE(units.err.find("--units"), std::string::npos) << units.err;
  const Result missing = cli("simulate --speed 10");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.err.find("--duration"), std::string::npos) << missing.err;
}

TEST(Cli, EverySubcommandHasHelp) {
  for (const char* sub : {"params", "eig", "locus", "critical", "simulate"}) {
    const Result r = cli(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("--units"), std::string::npos) << sub;
  }
}

// The nonlinear commands.

TEST(Cli, HuntingPrintsTheIssuesJsonShape) {
  const auto j = json(cli("hunting --from 24 --to 42 --step 6 --duration 6 --json"));
  ASSERT_TRUE(j.contains("onset_speed_ft_s"));
  ASSERT_TRUE(j.contains("flange_contact_speed_ft_s"));
  ASSERT_EQ(j["runs"].size(), 4u);
  for (const auto& r : j["runs"]) {
    for (const char* k : {"speed_ft_s", "class", "amplitude_ft", "frequency_rad_s"})
      EXPECT_TRUE(r.contains(k)) << k;
  }
  EXPECT_NEAR(j["runs"][0]["speed_ft_s"].get<double>(), 24.0, 1e-9);
  EXPECT_EQ(j["runs"][0]["class"], "decaying");
  // The default is NLINMOD's contact table (a flange, not the cone's derailing edge): at 42 ft/s
  // the thesis truck hunts in flange contact to the end of the run.
  EXPECT_EQ(j["runs"][3]["class"], "flange-contact-hunting");
  EXPECT_GE(j["runs"][3]["last_flange_contact_s"].get<double>(),
            j["runs"][3]["end_time_s"].get<double>() - 2.0);
  EXPECT_NEAR(j["flange_contact_speed_ft_s"].get<double>(), 42.0, 1e-9);
  EXPECT_EQ(j["model_options"]["listing_mode"], false);
  EXPECT_NE(j["model_options"]["geometry"].get<std::string>().find("contact table"),
            std::string::npos);
  EXPECT_NE(j["model_options"]["creep_coefficients"].get<std::string>().find("Hertz/Kalker"),
            std::string::npos);
}

TEST(Cli, SimulateNonlinearWritesDiagnosticColumns) {
  const fs::path dir = scratch();
  const fs::path csv = dir / "run.csv";
  const Result r = cli("simulate --model nonlinear --speed 25 --duration 0.5 --diagnostics --csv " +
                       csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(slurp(csv));
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header.rfind("t,x,xdot,yaw,yawdot,warp,warpdot,delta_1,r_1,R_1,", 0), 0u);
  EXPECT_NE(header.find("flange_4,M_bear"), std::string::npos);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','),
            std::count(first.begin(), first.end(), ','));
  int rows = 1;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 501);  // 0 to 0.5 s at 1 ms
  fs::remove_all(dir);
}

TEST(Cli, SimulateNonlinearRk4ListingModeAndStatus) {
  // On the cone (no flange: its clearance is the end of the range) hunting at 45 ft/s derails.
  const auto j =
      json(cli("simulate --model nonlinear --speed 45 --duration 2 --listing-mode "
               "--geometry conical --creep constant --step 2e-4 --json"));
  EXPECT_EQ(j["model_options"]["integrator"], "rk4");
  EXPECT_EQ(j["model_options"]["listing_mode"], true);
  EXPECT_EQ(j["status"], "flange-climb-derailment");
  EXPECT_LT(j["end_time_s"].get<double>(), 2.0);
}

TEST(Cli, CreepHertzKalkerExactIsTheTabulatedDefaultsReference) {
  // --creep hertz-kalker (the default, tabulated) and hertz-kalker-exact (per evaluation): the
  // same run to the tabulation's accuracy, and each says which it is.
  const auto t = json(cli("simulate --model nonlinear --speed 25 --duration 0.3 --json"));
  const auto e =
      json(cli("simulate --model nonlinear --speed 25 --duration 0.3 --creep "
               "hertz-kalker-exact --json"));
  EXPECT_NE(t["model_options"]["creep_coefficients"].get<std::string>().find("tabulated"),
            std::string::npos);
  EXPECT_NE(e["model_options"]["creep_coefficients"].get<std::string>().find("per wheel and "
                                                                             "evaluation"),
            std::string::npos);
  EXPECT_EQ(t["status"], "completed");
  EXPECT_EQ(e["status"], "completed");
  for (const char* k : {"x", "yaw", "warp"})
    EXPECT_NEAR(t["final"][k].get<double>(), e["final"][k].get<double>(),
                1e-5 * std::abs(e["final"][k].get<double>()))
        << k;
}

TEST(Cli, NonlinearBadSpeedIsAnErrorWithAMessage) {
  const Result r = cli("simulate --model nonlinear --speed 0 --duration 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("speed"), std::string::npos);
  const Result h = cli("hunting --from 20 --to 10 --step 1");
  EXPECT_EQ(h.exit_code, 2);
}

TEST(Cli, BifurcationWritesBothSweeps) {
  const fs::path dir = scratch();
  const fs::path csv = dir / "bif.csv";
  const Result r = cli("bifurcation --from 28 --to 32 --step 2 --duration 4 --csv " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = slurp(csv);
  EXPECT_EQ(text.rfind("sweep,speed,amplitude,frequency,class\n", 0), 0u);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 7);  // header + 3 up + 3 down
  EXPECT_NE(text.find("down,32,"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Cli, ValidatePutsEveryLinearRowInsideTheTolerances) {
  const auto j = json(cli("validate --skip-nonlinear --json"));
  EXPECT_EQ(j["summary"]["table6_rows_within_tolerance"], 23);
  EXPECT_EQ(j["summary"]["table8_linmod_within_tolerance"], 7);
  ASSERT_EQ(j["table2_experiment"].size(), 22u);
  // The thesis: the models put hunting above the experiment (Table 4).
  for (const auto& r : j["table8"]) EXPECT_GT(r["linmod_above_experiment"].get<double>(), 0);
}

TEST(Cli, ManPageDocumentsEverySubcommand) {
  // The man page is written by hand: this keeps it from drifting behind the CLI.
  const Result r = cli("--help");
  ASSERT_EQ(r.exit_code, 0);
  const std::string man = slurp(RRW_MAN_PAGE);
  ASSERT_FALSE(man.empty());
  std::istringstream help(r.out.substr(r.out.find("Subcommands:")));
  std::string line;
  std::getline(help, line);
  int documented = 0;
  while (std::getline(help, line)) {
    std::istringstream words(line);
    std::string name;
    if (!(words >> name)) continue;
    EXPECT_NE(man.find(".SS " + name + "\n"), std::string::npos) << "man page lacks " << name;
    ++documented;
  }
  EXPECT_GE(documented, 5);
}
