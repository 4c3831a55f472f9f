// The recording readers on good files of every shape they accept, and on a catalogue of bad ones,
// each with the message (file, line, column) a user would read.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rrw/gaussian_noise.hpp"
#include "rrw/recording_csv.hpp"
#include "rrw/recording_readers.hpp"

using namespace rrw;
namespace fs = std::filesystem;

namespace {

Recording processed(const std::string& text, RecordingReadOptions o = {}) {
  std::istringstream in(text);
  auto r = readProcessedRecording(in, "f.csv", o);
  EXPECT_TRUE(r.has_value());
  return std::move(*r);
}

// The message of the RecordingError `text` raises, or "" when it reads.
std::string processedError(const std::string& text, RecordingReadOptions o = {}) {
  try {
    processed(text, o);
  } catch (const RecordingError& e) {
    return e.what();
  }
  return "";
}

fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = fs::temp_directory_path() /
                 (std::string("rrw-rec-") + info->name() + "-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

const double kFt = 0.3048;

}  // namespace

TEST(RecordingText, DetectsEachDelimiter) {
  struct Case {
    const char* text;
    Delimiter expected;
  };
  for (const Case& c : {Case{"t,x,yaw,warp\n0,1,2,3\n0.1,1,2,3\n", Delimiter::Comma},
                        Case{"t\tx\tyaw\twarp\n0\t1\t2\t3\n0.1\t1\t2\t3\n", Delimiter::Tab},
                        Case{"t;x;yaw;warp\n0;1;2;3\n0.1;1;2;3\n", Delimiter::Semicolon},
                        Case{"t x yaw warp\n 0  1 2   3\n0.1 1 2 3\n", Delimiter::Whitespace},
                        Case{"time (s), x (ft), yaw (rad), warp (rad)\n0, 1, 2, 3\n0.1, 1, 2, 3\n",
                             Delimiter::Comma}}) {
    const Recording r = processed(c.text);
    EXPECT_EQ(r.delimiter, c.expected) << c.text;
    EXPECT_TRUE(r.had_header);
    ASSERT_EQ(r.size(), 2u) << c.text;
    EXPECT_DOUBLE_EQ(r.t[1], 0.1);
    EXPECT_DOUBLE_EQ(r.channel(Channel::X)[0], 1 * kFt);
    EXPECT_DOUBLE_EQ(r.channel(Channel::Warp)[1], 3.0);
  }
}

TEST(RecordingText, CommentsBlankLinesCrlfBomQuotesAndTrailingDelimiters) {
  const std::string text =
      "\xEF\xBB\xBF# SYNTHETIC test file\r\n"
      "#second comment\r\n"
      "\r\n"
      "\"t\",\"x [mm]\",\"yaw (deg)\",\"warp\",\r\n"
      "0,1.5,90,0.25,\r\n"
      "   # a comment among the data\r\n"
      "+0.01,-2e0,-45,1.5D-01,\r\n";
  const Recording r = processed(text);
  EXPECT_EQ(r.comments.size(), 2u);
  EXPECT_EQ(r.comments[0], "SYNTHETIC test file");
  EXPECT_EQ(r.comments[1], "second comment");
  EXPECT_TRUE(r.synthetic());
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r.channel(Channel::X)[0], 1.5e-3);
  EXPECT_DOUBLE_EQ(r.channel(Channel::X)[1], -2e-3);
  EXPECT_NEAR(r.channel(Channel::Yaw)[0], std::acos(0.0), 1e-15);
  EXPECT_DOUBLE_EQ(r.channel(Channel::Warp)[1], 0.15);  // Fortran D exponent
  EXPECT_DOUBLE_EQ(r.t[1], 0.01);
}

TEST(RecordingText, CarriageReturnOnlyLineEndsAreLineEnds) {
  // Classic Mac OS line ends: without them being taken as ends, the whole file is one line that
  // starts with '#', and the reader said it held only comments.
  const Recording r = processed("# old Mac file\rt,x,yaw,warp\r0,1,2,3\r\r0.1,1,2,3\r");
  ASSERT_EQ(r.comments.size(), 1u);
  EXPECT_EQ(r.comments[0], "old Mac file");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r.t[1], 0.1);
  EXPECT_DOUBLE_EQ(r.channel(Channel::Warp)[1], 3.0);
  // Mixed ends, and a file without a final line end, count lines as an editor does.
  EXPECT_EQ(processedError("t,x,yaw,warp\r\n0,1,2,3\r0.1,1,2,3\n0.2,1,x,3"),
            "f.csv:4: column 3 (yaw): 'x' is not a number (the file ends inside this line: "
            "truncated?)");
}

TEST(RecordingText, CarriageReturnOnlyLineEndsAcrossReadChunks) {
  // More than one 1 MiB read chunk, so that some "\r" ends a chunk.
  std::string text = "t,x,yaw,warp\r";
  const int rows = 120000;
  for (int i = 0; i < rows; ++i) text += std::to_string(i) + ",1.25,2,3\r";
  ASSERT_GT(text.size(), std::size_t{1} << 20);
  const Recording r = processed(text);
  ASSERT_EQ(r.size(), static_cast<std::size_t>(rows));
  EXPECT_DOUBLE_EQ(r.t.back(), rows - 1);
}

TEST(RecordingText, DecimalCommasAreNamedWithTheirLine) {
  EXPECT_EQ(processedError("t;x;yaw;warp\n0;1,5;2;3\n0,1;1,5;2;3\n"),
            "f.csv:2: column 2 (x): '1,5' has a decimal comma: write numbers with a decimal point "
            "('1.5')");
  // Without a header the first line is all decimal commas.
  EXPECT_EQ(processedError("0;1,5;2;3\n0,1;1,5;2,25;3\n"),
            "f.csv:1: column 2: '1,5' has a decimal comma: write numbers with a decimal point "
            "('1.5')");
  // A decimal comma past the sampled lines.
  std::string text = "t;x;yaw;warp\n";
  for (int i = 0; i < 100; ++i) text += std::to_string(i) + ";1;2;3\n";
  text += "100;1;-2,25;3\n";
  EXPECT_EQ(processedError(text),
            "f.csv:102: column 3 (yaw): '-2,25' has a decimal comma: write numbers with a decimal "
            "point ('-2.25')");
}

TEST(RecordingText, ReadsSimulateOutputAndIgnoresItsVelocityColumns) {
  const Recording r = processed(
      "t,x,xdot,yaw,yawdot,warp,warpdot\n0,-0.011,0,0,0,0,0\n0.01,-0.0109,0.02,1e-5,3,2e-5,4\n");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r.channel(Channel::X)[0], -0.011 * kFt);
  EXPECT_DOUBLE_EQ(r.channel(Channel::Yaw)[1], 1e-5);
  EXPECT_DOUBLE_EQ(r.channel(Channel::Warp)[1], 2e-5);
}

TEST(RecordingText, NoHeaderAndSampleRate) {
  const Recording a = processed("0 1 2 3\n0.5 4 5 6\n");
  EXPECT_FALSE(a.had_header);
  EXPECT_DOUBLE_EQ(a.t[1], 0.5);
  RecordingReadOptions o;
  o.sample_rate = 200;
  o.length_unit = "m";
  const Recording b = processed("1,2,3\n4,5,6\n7,8,9\n", o);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_DOUBLE_EQ(b.t[2], 0.01);
  EXPECT_DOUBLE_EQ(b.channel(Channel::X)[2], 7.0);
  const Recording c = processed("x\n1\n2\n3\n", o);  // one column, timed by the rate
  EXPECT_DOUBLE_EQ(c.t[1], 0.005);
  EXPECT_FALSE(c.has(Channel::Yaw));
}

// The import dialog's column choice for processed files: the chosen columns replace the header's
// names, a chosen column keeps its header unit, unset roles are absent, and a missing one is named.
TEST(RecordingText, ChosenProcessedColumnsReplaceTheHeaderNames) {
  const std::string file = "time [ms],a [mm],b,c\n0,1,2,3\n10,4,5,6\n";
  RecordingReadOptions o;
  o.processed_columns[0].name = "time [ms]";
  o.processed_columns[1].index = 2;  // a, in mm by its header
  o.processed_columns[3].name = "C";  // matched ignoring case; in the default angle unit
  o.angle_unit = "mrad";
  const Recording r = processed(file, o);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r.t[1], 0.010);
  EXPECT_DOUBLE_EQ(r.channel(Channel::X)[1], 4e-3);
  EXPECT_FALSE(r.has(Channel::Yaw));
  EXPECT_DOUBLE_EQ(r.channel(Channel::Warp)[1], 6e-3);
  o.processed_columns[2].name = "yaw";
  EXPECT_EQ(processedError(file, o),
            "f.csv:1: no column 'yaw' for yaw (the header has 'time [ms]', 'a [mm]', 'b', 'c')");
  o.processed_columns[2] = {};
  o.processed_columns[0] = {};
  EXPECT_EQ(processedError(file, o), "f.csv:1: no time column chosen and no sample rate given");
  // Without a header, positions work and any column count is fine.
  RecordingReadOptions p;
  p.processed_columns[0].index = 5;
  p.processed_columns[1].index = 1;
  const Recording q = processed("7,0,0,0,0.5\n8,0,0,0,1.5\n", p);
  EXPECT_DOUBLE_EQ(q.t[1], 1.5);
  EXPECT_DOUBLE_EQ(q.channel(Channel::X)[1], 8 * kFt);
  EXPECT_EQ(detectProcessedColumns({"t [s]", "xdot", "X (mm)", "theta_w"}),
            (std::array<int, 4>{0, 2, -1, 3}));
  EXPECT_EQ(headerUnit("X (mm)"), "mm");
}

TEST(RecordingText, CatalogueOfBadFiles) {
  struct Case {
    const char* what;
    std::string text;
    std::string message;  // the whole of what()
  };
  const std::vector<Case> cases{
      {"empty", "", "f.csv: the file is empty"},
      {"comments only", "# nothing\n\n# here\n",
       "f.csv: holds no data rows (only comments or blank lines)"},
      {"header only", "# c\nt,x,yaw,warp\n", "f.csv:2: has a header but no data rows"},
      {"non-numeric", "t,x,yaw,warp\n0,1,2,3\n0.1,abc,2,3\n",
       "f.csv:3: column 2 (x): 'abc' is not a number"},
      {"empty cell", "t,x,yaw,warp\n0,1,,3\n", "f.csv:2: column 3 (yaw): empty cell"},
      {"ragged short", "t,x,yaw,warp\n0,1,2,3\n0.1,1,2\n0.2,1,2,3\n",
       "f.csv:3: column 4 (warp): row has 3 cells, expected 4"},
      {"ragged long", "t,x,yaw,warp\n0,1,2,3,4\n",
       "f.csv:2: column 5: row has 5 cells, expected 4"},
      {"decreasing time", "t,x,yaw,warp\n0,1,2,3\n0.2,1,2,3\n0.1,1,2,3\n",
       "f.csv:4: column 1 (t): time 0.1 is before the previous row's 0.2: time must increase"},
      {"repeated time", "t,x,yaw,warp\n0,1,2,3\n0,1,2,3\n",
       "f.csv:3: column 1 (t): time 0 repeats the previous row's time: time must increase"},
      {"NaN", "t,x,yaw,warp\n0,1,2,3\n0.1,1,nan,3\n",
       "f.csv:3: column 3 (yaw): 'nan' is not a finite number"},
      {"infinity", "t,x,yaw,warp\n0,inf,2,3\n",
       "f.csv:2: column 2 (x): 'inf' is not a finite number"},
      {"overflow", "t,x\n0,1e999\n",
       "f.csv:2: column 2 (x): '1e999' is out of the range of a double"},
      {"truncated last line", "t,x,yaw,warp\n0,1,2,3\n0.1,1,2",
       "f.csv:3: column 4 (warp): row has 3 cells, expected 4 (the file ends inside this line: "
       "truncated?)"},
      {"unclosed quote", "t,x\n0,\"1\n",
       "f.csv:2: column 2 (x): quote opened but not closed on this line"},
      {"NUL byte", std::string("t,x\n0,1\0\n", 9), "f.csv:2: contains a NUL byte: not a text file"},
      {"Fortran overflow", "t x\n0 **********\n",
       "f.csv:2: column 2 (x): '**********' is a Fortran field overflow, not a number"},
      {"no channel", "t,a,b\n0,1,2\n",
       "f.csv:1: no column named x, yaw or warp (also accepted: x_t, lateral, theta_t, theta_w, "
       "with a unit as in 'x [ft]')"},
      {"no time", "x,yaw\n1,2\n",
       "f.csv:1: no time column ('t' or 'time') and no sample rate given"},
      {"unknown unit", "t,x [furlong]\n0,1\n",
       "f.csv:1: column 2 (x [furlong]): unit: unknown length unit 'furlong' (known: m, mm, cm, "
       "ft, in)"},
      {"two x columns", "t,x,X\n0,1,2\n",
       "f.csv:1: column 3 (X): a second x column (the first is 2)"},
      {"no header, wrong width", "0,1\n1,2\n",
       "f.csv: without a header row a processed file has the 4 columns t, x, yaw, warp (or 3 with "
       "a sample rate); this one has 2"},
  };
  for (const Case& c : cases) EXPECT_EQ(processedError(c.text), c.message) << c.what;
}

TEST(RecordingText, TruncationIsSeenAtAnyLengthOfFile) {
  // Around the 64 lines the reader samples to detect the layout, and well past them.
  for (int rows : {62, 63, 64, 65, 500}) {
    std::string text = "t,x\n";
    for (int i = 0; i < rows; ++i) text += std::to_string(i) + ",1\n";
    text += "1000,";
    EXPECT_EQ(processedError(text),
              "f.csv:" + std::to_string(rows + 2) +
                  ": column 2 (x): row has 1 cells, expected 2 (the file ends inside this "
                  "line: truncated?)")
        << rows;
    EXPECT_EQ(processed(text.substr(0, text.size() - 5) + "1000,1").size(),
              static_cast<std::size_t>(rows + 1))
        << "a last line without a line end is fine when it is whole";
  }
}

TEST(RecordingText, ALineOverOneMebibyteIsRefused) {
  std::string text = "t,x\n0," + std::string(1 << 21, '1');
  EXPECT_EQ(processedError(text), "f.csv:2: line is longer than 1 MiB: not a delimited text file?");
}

TEST(RecordingText, SkipPolicyCountsEveryBadLineAndKeepsTheFirstDetails) {
  std::string text = "t,x\n";
  for (int i = 0; i < 100; ++i) text += std::to_string(i) + (i % 4 == 3 ? ",bad\n" : ",1\n");
  text += "99,1\n";  // the line with t = 99 above was bad, so this one follows t = 98
  RecordingReadOptions o;
  o.text.bad_lines = BadLinePolicy::Skip;
  const Recording r = processed(text, o);
  EXPECT_EQ(r.skipped.count, 25u);
  EXPECT_EQ(r.size(), 76u);
  ASSERT_EQ(r.skipped.first.size(), SkipReport::kDetailsKept);
  EXPECT_EQ(r.skipped.first[0].line, 5u);
  EXPECT_EQ(r.skipped.first[0].column, 2);
  EXPECT_EQ(r.skipped.first[0].message, "'bad' is not a number");
  // Skipping never hides that nothing was usable.
  EXPECT_EQ(processedError("t,x\n0,a\n1,b\n", o),
            "f.csv: no usable data rows: all 2 were bad (the first, line 2: 'a' is not a number)");
}

TEST(RecordingText, SkippedLinesKeepTheSampleClock) {
  RecordingReadOptions o;
  o.text.bad_lines = BadLinePolicy::Skip;
  o.sample_rate = 10;
  const Recording r = processed("x\n1\nbad\n3\n", o);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r.t[1], 0.2);
}

TEST(RecordingText, HugeFileStreamsWithProgressAndCancels) {
  const fs::path dir = scratch();
  const fs::path file = dir / "huge.csv";
  constexpr int kRows = 1'000'000;
  {
    std::ofstream out(file);
    out << "# generated by the test\nt,x,yaw,warp\n";
    char line[96];
    for (int i = 0; i < kRows; ++i) {
      std::snprintf(line, sizeof line, "%.4f,%.6f,%.6f,%.6f\n", i * 1e-4, std::sin(i * 1e-3),
                    1e-3 * i / kRows, -1e-3);
      out << line;
    }
  }
  const auto bytes = fs::file_size(file);
  RecordingReadOptions o;
  std::uint64_t calls = 0, lastBytes = 0;
  o.progress = [&](const ReadProgress& p) {
    ++calls;
    EXPECT_GE(p.bytes_done, lastBytes);
    EXPECT_EQ(p.bytes_total, bytes);
    lastBytes = p.bytes_done;
    return true;
  };
  const auto r = readProcessedRecording(file, o);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->size(), static_cast<std::size_t>(kRows));
  EXPECT_EQ(lastBytes, bytes);
  EXPECT_GE(calls, bytes / (1 << 20));
  EXPECT_NEAR(r->t.back(), (kRows - 1) * 1e-4, 1e-9);
  EXPECT_NEAR(r->channel(Channel::X)[123456], std::sin(123.456) * kFt, 1e-6 * kFt);
  // Memory: doubles only, reserved once from the file size and the first lines' length, so not
  // the up-to-2x slack of growth by doubling.
  EXPECT_LE(r->t.capacity(), static_cast<std::size_t>(kRows * 1.25));
  EXPECT_LE(r->channel(Channel::X).capacity(), static_cast<std::size_t>(kRows * 1.25));

  int seen = 0;
  o.progress = [&](const ReadProgress& p) {
    ++seen;
    return p.bytes_done < bytes / 3;
  };
  EXPECT_FALSE(readProcessedRecording(file, o).has_value());
  EXPECT_LE(seen, 20);
  fs::remove_all(dir);
}

TEST(RecordingText, MissingFileAndDirectoryAreClearErrors) {
  try {
    readProcessedRecording(fs::path("/nonexistent/run.csv"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/run.csv: cannot open"), std::string::npos);
  }
  EXPECT_THROW(readProcessedRecording(fs::temp_directory_path()), InputError);
}

TEST(RecordingCsv, WrittenFileReadsBackWithItsUnits) {
  Recording r;
  for (int i = 0; i < 50; ++i) {
    r.t.push_back(i * 0.005);
    r.channel(Channel::X).push_back(1e-3 * std::sin(i * 0.3));
    r.channel(Channel::Yaw).push_back(1e-4 * std::cos(i * 0.3));
    r.channel(Channel::Warp).push_back(-2e-4 * i);
  }
  for (UnitSystem u : {UnitSystem::Imperial, UnitSystem::SI}) {
    std::ostringstream out;
    writeProcessedCsv(out, r, u, {"SYNTHETIC round trip"});
    RecordingReadOptions o;
    o.length_unit = "in";  // must not matter: the header names the unit
    const Recording back = processed(out.str(), o);
    EXPECT_TRUE(back.synthetic());
    ASSERT_EQ(back.size(), r.size());
    for (std::size_t i = 0; i < r.size(); ++i) {
      EXPECT_NEAR(back.t[i], r.t[i], 1e-12);
      for (Channel c : kChannels)
        EXPECT_NEAR(back.channel(c)[i], r.channel(c)[i], 1e-9 * (std::abs(r.channel(c)[i]) + 1e-9));
    }
  }
}

TEST(RecordingData, TimeHistoryVelocitiesAreExactForAQuadratic) {
  Recording r;
  for (double t : {0.0, 0.1, 0.25, 0.3, 0.5}) {
    r.t.push_back(t);
    r.channel(Channel::X).push_back(2 * t * t - t + 1);
  }
  const TimeHistory h = toTimeHistory(r);
  for (std::size_t i = 0; i < h.size(); ++i) {
    EXPECT_NEAR(h[i].q[kXDot], 4 * r.t[i] - 1, 1e-12) << i;
    EXPECT_EQ(h[i].q[kYaw], 0.0);
  }
}

// --- LAT, YAW, WARP ---------------------------------------------------------------------------

TEST(ThesisOutput, ReadsFormat4XF10_7_4XF15_7AndMergesTheThree) {
  const fs::path dir = scratch();
  // WRITE(10,200) T, Q(1) with 200 FORMAT(4X,F10.7,4X,F15.7), as LINMOD does.
  auto write = [&](const char* name, double scale) {
    std::ofstream out(dir / name);
    char line[64];
    for (int i = 1; i <= 5; ++i) {
      std::snprintf(line, sizeof line, "    %10.7f    %15.7f\n", i * 0.01, scale * -0.011 / i);
      out << line;
    }
  };
  write("LAT", 1.0);
  write("YAW", 0.1);
  write("WARP", 0.2);
  const auto lat = readThesisOutput(dir / "LAT");
  ASSERT_TRUE(lat);
  EXPECT_EQ(lat->kind, RecordingKind::ThesisOutput);
  EXPECT_EQ(lat->delimiter, Delimiter::Whitespace);
  EXPECT_TRUE(lat->has(Channel::X));
  EXPECT_FALSE(lat->has(Channel::Yaw));
  EXPECT_DOUBLE_EQ(lat->channel(Channel::X)[0], -0.011 * kFt);
  const auto all = readThesisOutputSet(dir / "LAT", dir / "YAW", dir / "WARP");
  ASSERT_TRUE(all);
  EXPECT_DOUBLE_EQ(all->channel(Channel::Yaw)[1], -0.0011 / 2);
  EXPECT_DOUBLE_EQ(all->channel(Channel::Warp)[4], -0.0022 / 5);
  EXPECT_EQ(thesisOutputChannel("out/warp.dat"), Channel::Warp);
  EXPECT_FALSE(thesisOutputChannel("run.csv"));
  std::ofstream(dir / "run.txt") << "0 1\n1 2\n";
  EXPECT_THROW(readThesisOutput(dir / "run.txt"), InputError);  // which quantity is it?
  EXPECT_TRUE(readThesisOutput(dir / "run.txt", {}, Channel::Yaw)->has(Channel::Yaw));
  fs::remove_all(dir);
}

TEST(ThesisOutput, BadFiles) {
  auto error = [](const std::string& text) -> std::string {
    std::istringstream in(text);
    try {
      readThesisOutput(in, "LAT", Channel::X, {});
    } catch (const RecordingError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error("0.01 1 2\n"),
            "LAT: a LAT/YAW/WARP file has 2 columns (time, value); this one has 3");
  EXPECT_EQ(error("    0.0100000      -0.0110000\n    0.0100000      -0.0109000\n"),
            "LAT:2: column 1: time 0.01 repeats the previous row's time: time must increase");
  EXPECT_EQ(error("    0.0100000      -0.0110000\n    0.02000"),
            "LAT:2: column 2: row has 1 cells, expected 2 (the file ends inside this line: "
            "truncated?)");
}
