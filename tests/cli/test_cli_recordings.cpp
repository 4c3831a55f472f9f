// rollerrig-cli fit, convert and synth-recording as scripts use them: the real binary on the
// bundled example recordings, the files it writes, its messages and exit codes.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.hpp"
#include "rrw/decay_fit.hpp"
#include "rrw/modal_analysis.hpp"
#include "rrw/presets.hpp"
#include "rrw/recording_readers.hpp"

namespace fs = std::filesystem;
using rrw::test::cli;
using rrw::test::json;
using rrw::test::runCommand;
using rrw::test::scratch;
using rrw::test::slurp;
using Result = rrw::test::CliResult;

namespace {

const fs::path kExamples = fs::path(RRW_SOURCE_DIR) / "resources" / "recordings";
std::string example(const std::string& name) { return (kExamples / name).string(); }

rrw::Mode hunting(double ftps) {
  const rrw::ModalAnalysis m = rrw::analyseModes(rrw::thesisParameterSet().values, ftps * 0.3048);
  return m.modes.at(static_cast<std::size_t>(m.hunting_mode));
}

}  // namespace

TEST(CliRecordings, FitOfTheProcessedExampleFollowsTheJsonContract) {
  const auto j =
      json(cli("fit " + example("synthetic-vt1989-19.85fps-processed.csv") + " --from 0.5 --json"));
  for (const char* key : {"zeta", "wn_rad_s", "amplitude", "phase_rad", "offset", "rms_residual"})
    EXPECT_TRUE(j[key].is_number()) << key;
  for (const char* key : {"zeta", "wn_rad_s", "amplitude", "phase_rad", "offset"})
    EXPECT_TRUE(j["stderr"][key].is_number()) << key;
  EXPECT_TRUE(j["synthetic"].get<bool>());
  EXPECT_EQ(j["column"], "x");
  EXPECT_EQ(j["value_unit"], "ft");
  EXPECT_EQ(j["status"], "converged");
  EXPECT_TRUE(j["warning"].is_null());
  const rrw::Mode h = hunting(19.85);
  // Noise (4 standard errors) plus the slow real mode's bias of a fit from the release
  // (test_decay_fit.cpp: 1e-3 in zeta, 0.005 rad/s in wn).
  EXPECT_NEAR(j["zeta"].get<double>(), h.damping_ratio,
              4 * j["stderr"]["zeta"].get<double>() + 1e-3);
  EXPECT_NEAR(j["wn_rad_s"].get<double>(), h.natural_frequency,
              4 * j["stderr"]["wn_rad_s"].get<double>() + 5e-3);
  EXPECT_NEAR(j["amplitude"].get<double>(), 0.011, 0.001);  // released from 0.011 ft
}

// Without --from the window starts at the detected release, as in the GUI: the bundled raw
// example (released at 0.5 s after sitting still) fits to its hunting mode, as it does from an
// explicit --from at that release; fitted from its flat start it would not (zeta 0.028).
TEST(CliRecordings, WithoutFromTheFitStartsAtTheDetectedRelease) {
  const std::string file = example("synthetic-vt1989-19.85fps.csv") + " --profile " +
                           example("synthetic-vt1989-19.85fps.profile.json");
  const auto j = json(cli("fit " + file + " --json"));
  EXPECT_EQ(j["window_from"], "detected release");
  const double release = j["time_origin_s"].get<double>();
  EXPECT_NEAR(release, 0.5, 0.01);  // the synth's header: released at t = 0.500 s
  const rrw::Mode h = hunting(19.85);
  EXPECT_NEAR(j["zeta"].get<double>(), h.damping_ratio, 2e-3);
  EXPECT_NEAR(j["wn_rad_s"].get<double>(), h.natural_frequency, 0.015);
  char from[64];
  std::snprintf(from, sizeof from, " --from %.17g --json", release);
  const auto given = json(cli("fit " + file + from));
  EXPECT_EQ(given["window_from"], "given");
  EXPECT_DOUBLE_EQ(given["zeta"].get<double>(), j["zeta"].get<double>());
  const auto flat = json(cli("fit " + file + " --from 0 --json"));
  EXPECT_GT(std::abs(flat["zeta"].get<double>() - h.damping_ratio), 0.02);
}

TEST(CliRecordings, RawWithProfileAndProcessedGiveTheSameFit) {
  const auto raw =
      json(cli("fit " + example("synthetic-vt1989-19.85fps.csv") + " --profile " +
               example("synthetic-vt1989-19.85fps.profile.json") + " --from 0.5 --json"));
  const auto pro =
      json(cli("fit " + example("synthetic-vt1989-19.85fps-processed.csv") + " --from 0.5 --json"));
  EXPECT_EQ(raw["kind"], "raw");
  EXPECT_EQ(pro["kind"], "processed");
  for (const char* key : {"zeta", "wn_rad_s", "amplitude", "phase_rad"})
    EXPECT_NEAR(raw[key].get<double>(), pro[key].get<double>(),
                1e-7 * std::abs(pro[key].get<double>()))
        << key;
  const auto si = json(cli("fit " + example("synthetic-vt1989-19.85fps-processed.csv") +
                           " --from 0.5 --units si --json"));
  EXPECT_NEAR(si["amplitude"].get<double>(), pro["amplitude"].get<double>() * 0.3048, 1e-12);
  EXPECT_EQ(si["value_unit"], "m");
}

TEST(CliRecordings, EveryExampleFitsToItsSpeedsHuntingMode) {
  for (double ftps : {14.18, 19.85, 25.53}) {
    char name[64];
    std::snprintf(name, sizeof name, "synthetic-vt1989-%.2ffps", ftps);
    const auto j = json(cli("fit " + example(std::string(name) + ".csv") + " --profile " +
                            example(std::string(name) + ".profile.json") + " --from 0.5 --json"));
    const rrw::Mode h = hunting(ftps);
    EXPECT_NEAR(j["zeta"].get<double>(), h.damping_ratio, 2e-3) << ftps;
    EXPECT_NEAR(j["wn_rad_s"].get<double>(), h.natural_frequency, 0.015) << ftps;
  }
}

TEST(CliRecordings, BundledExamplesAreWhatTheGeneratorMakes) {
  const fs::path dir = scratch();
  const Result r =
      runCommand("bash " + example("regenerate.sh") + " " + RRW_CLI_PATH + " " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    ++files;
    const fs::path committed = kExamples / entry.path().filename();
    ASSERT_TRUE(fs::exists(committed)) << committed;
    EXPECT_TRUE(slurp(entry.path()) == slurp(committed))
        << committed << " differs from what regenerate.sh makes";
  }
  EXPECT_EQ(files, 7);  // three recordings, three profiles, one processed file
  fs::remove_all(dir);
}

TEST(CliRecordings, ConvertWritesTheProcessedFormatAtomically) {
  const fs::path dir = scratch();
  const auto out = (dir / "run.csv").string();
  const Result r = cli("convert " + example("synthetic-vt1989-14.18fps.csv") + " --profile " +
                       example("synthetic-vt1989-14.18fps.profile.json") + " --csv " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = slurp(out);
  EXPECT_EQ(text.rfind("# SYNTHETIC", 0), 0u);
  EXPECT_NE(text.find("\nt [s],x [ft],yaw [rad],warp [rad]\n"), std::string::npos);
  // The converted file reads back as what the raw reader gives.
  const auto back = rrw::readProcessedRecording(fs::path(out));
  const auto raw = rrw::readRawRecording(
      example("synthetic-vt1989-14.18fps.csv"),
      rrw::loadImportProfile(example("synthetic-vt1989-14.18fps.profile.json")));
  ASSERT_TRUE(back && raw);
  ASSERT_EQ(back->size(), raw->size());
  for (std::size_t i = 0; i < raw->size(); i += 97)
    for (rrw::Channel c : rrw::kChannels)
      EXPECT_NEAR(back->channel(c)[i], raw->channel(c)[i],
                  1e-9 * std::abs(raw->channel(c)[i]) + 1e-15);
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1) << "a temporary file was left behind";
  fs::remove_all(dir);
}

TEST(CliRecordings, FitsSimulateOutputToTheEigenvalue) {
  const fs::path dir = scratch();
  const auto csv = (dir / "sim.csv").string();
  ASSERT_EQ(cli("simulate --speed 19.85 --duration 6 --step 0.005 --csv " + csv).exit_code, 0);
  const auto j = json(cli("fit " + csv + " --from 1 --json"));
  const rrw::Mode h = hunting(19.85);
  EXPECT_NEAR(j["zeta"].get<double>(), h.damping_ratio, 1e-3);
  EXPECT_NEAR(j["wn_rad_s"].get<double>(), h.natural_frequency, 1e-3);
  fs::remove_all(dir);
}

TEST(CliRecordings, BadLinesFailWithTheirPlaceOrAreSkippedAndReported) {
  const fs::path dir = scratch();
  const auto file = (dir / "run.csv").string();
  {
    std::ofstream out(file);
    out << "t,x,yaw,warp\n";
    for (int i = 0; i < 400; ++i) {
      const double t = i * 0.005;
      if (i == 7)
        out << "0.035,oops,0,0\n";
      else
        out << t << ',' << 0.01 * std::exp(-0.8 * t) * std::sin(11 * t) << ",0,0\n";
    }
  }
  const Result bad = cli("fit " + file + " --json");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find(file + ":9: column 2 (x): 'oops' is not a number"), std::string::npos)
      << bad.err;
  const Result skipped = cli("fit " + file + " --skip-bad-lines --json");
  ASSERT_EQ(skipped.exit_code, 0) << skipped.err;
  EXPECT_NE(skipped.err.find("skipped 1 bad line(s)"), std::string::npos) << skipped.err;
  EXPECT_NE(skipped.err.find("line 9, column 2: 'oops' is not a number"), std::string::npos)
      << skipped.err;
  EXPECT_EQ(nlohmann::json::parse(skipped.out)["skipped_lines"], 1);
  EXPECT_NEAR(nlohmann::json::parse(skipped.out)["wn_rad_s"].get<double>(), std::hypot(0.8, 11.0),
              1e-4);
  fs::remove_all(dir);
}

TEST(CliRecordings, ThesisOutputFileAndItsColumn) {
  const fs::path dir = scratch();
  {
    std::ofstream out(dir / "YAW");
    char line[64];
    for (int i = 0; i <= 300; ++i) {
      const double t = i * 0.01;
      std::snprintf(line, sizeof line, "    %10.7f    %15.7f\n", t,
                    2e-3 * std::exp(-0.5 * t) * std::sin(9 * t + 0.3));
      out << line;
    }
  }
  const auto j = json(cli("fit " + (dir / "YAW").string() + " --json"));
  EXPECT_EQ(j["kind"], "thesis-output");
  EXPECT_EQ(j["column"], "yaw");
  EXPECT_NEAR(j["wn_rad_s"].get<double>(), std::hypot(0.5, 9.0), 1e-3);  // F15.7 rounding
  const Result wrong = cli("fit " + (dir / "YAW").string() + " --column x");
  EXPECT_NE(wrong.exit_code, 0);
  fs::remove_all(dir);
}

TEST(CliRecordings, YawOfTheExampleIsNoDecayingSinusoidAndTheFitSaysSo) {
  // The yaw of these recordings is dominated by the slow real mode's drift and sensor noise.
  const Result r = cli("fit " + example("synthetic-vt1989-19.85fps-processed.csv") +
                       " --from 0.5 --column yaw --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["warning"].is_string());
  EXPECT_NE(r.err.find("warning"), std::string::npos);
}

TEST(CliRecordings, UsageErrors) {
  EXPECT_NE(cli("fit /nonexistent.csv").exit_code, 0);
  const Result noProfile = cli("fit " + example("synthetic-vt1989-19.85fps.csv") + " --format raw");
  EXPECT_EQ(noProfile.exit_code, 2);
  EXPECT_NE(noProfile.err.find("--profile"), std::string::npos);
  const Result window =
      cli("fit " + example("synthetic-vt1989-19.85fps-processed.csv") + " --from 4.99 --to 5");
  EXPECT_EQ(window.exit_code, 2);
  EXPECT_NE(window.err.find("at least 10"), std::string::npos) << window.err;
  EXPECT_EQ(cli("synth-recording --speed 19.85 --csv -").exit_code, 2);
}
