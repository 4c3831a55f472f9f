// The WHRAILA1 contact table: the bundled resource, the parser's validation, the model-scale
// geometry in the corrected and the thesis-listing modes.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "rrw/contact_table_geometry.hpp"
#include "rrw/presets.hpp"
#include "rrw/resources.hpp"
#include "rrw/table_interpolation.hpp"

using namespace rrw;

namespace {

constexpr double kInch = 0.0254;
constexpr double kFt = 0.3048;
Parameters thesis() { return thesisParameterSet().values; }

// Model lateral displacement (m) of a full-size table position (in): 1/5 scale.
double modelY(double xw_in) { return xw_in / 60.0 * kFt; }

TableGeometry corrected() { return TableGeometry(bundledContactTable(), thesis()); }
TableGeometry listing() {
  return TableGeometry(bundledContactTable(), thesis(), {.mode = ContactTableMode::ThesisListing});
}

// The message of the InputError `text` raises when parsed, or "" when it parses.
std::string parseError(const std::string& text) {
  try {
    parseContactTable(text, "bad.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kGoodRows =
    "# a small user table\n"
    "1 -0.02 16.50 7.1 16.46 7.1 0.05 0.05 -0.0001\n"
    "2 -0.01 16.49 7.1 16.47 7.1 0.05 0.05 -0.00005\n"
    "3  0.00 16.48 7.1 16.48 7.1 0.05 0.05 0\n"
    "4  0.01 16.47 7.1 16.49 7.1 0.05 0.05 0.00005\n";

}  // namespace

TEST(ContactTable, BundledTableHas241RowsAsPrinted) {
  const ContactTable t = bundledContactTable();
  ASSERT_EQ(t.rows.size(), 241u);
  EXPECT_DOUBLE_EQ(t.rows.front().xw, -1.2);
  EXPECT_DOUBLE_EQ(t.rows.back().xw, 1.2);
  EXPECT_NEAR(t.step(), 0.01, 1e-15);
  // Appendix C, row 121 (centred) and row 190 (first left-flange row), as printed.
  const ContactTableRow& c = t.rows[120];
  EXPECT_DOUBLE_EQ(c.xw, 0.0);
  EXPECT_DOUBLE_EQ(c.rr, 16.48351);
  EXPECT_DOUBLE_EQ(c.yl, 7.12197);
  EXPECT_DOUBLE_EQ(c.mr, 0.04995);
  const ContactTableRow& f = t.rows[189];
  EXPECT_DOUBLE_EQ(f.rl, 16.75128);
  EXPECT_DOUBLE_EQ(f.ml, 0.70072);
  EXPECT_DOUBLE_EQ(f.wr, 0.001277);
  // The last column of rows 163-226 (printed under a header that calls it MR) is WR.
  EXPECT_DOUBLE_EQ(t.rows[162].wr, 0.000726);
  EXPECT_NE(t.source.find("whraila1_aar_wide_flange_132re.txt"), std::string::npos);
}

TEST(ContactTable, ResourceDirectoryFollowsTheEnvironment) {
  // Per process: other builds on this machine may run the same test at the same time.
  const auto dir =
      std::filesystem::temp_directory_path() / ("rrw_resource_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir / "contact");
  std::ofstream(dir / "contact" / "mine.txt") << kGoodRows;
  ASSERT_EQ(setenv("RRW_RESOURCE_DIR", dir.c_str(), 1), 0);
  EXPECT_EQ(resourceDir(), dir);
  EXPECT_EQ(readContactTable(resourcePath("contact/mine.txt")).rows.size(), 4u);
  try {
    resourcePath("contact/whraila1_aar_wide_flange_132re.txt");
    ADD_FAILURE() << "a missing resource must be an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("RRW_RESOURCE_DIR"), std::string::npos) << e.what();
  }
  unsetenv("RRW_RESOURCE_DIR");
  EXPECT_EQ(bundledContactTable().rows.size(), 241u);  // the source tree's resources again
  std::filesystem::remove_all(dir);
}

TEST(ContactTable, ResourceDirectoryIsFoundFromTheExecutable) {
  // No override: <exe dir>/../share/rollerrig first, then the build tree's share/rollerrig (a
  // link to the source's resources/); the test runs from the build tree, so it finds the latter.
  ASSERT_EQ(std::getenv("RRW_RESOURCE_DIR"), nullptr) << "the test wants no override";
  const auto exeDir = std::filesystem::read_symlink("/proc/self/exe").parent_path();
  const auto places = resourceSearchPath();
  ASSERT_GE(places.size(), 1u);
  EXPECT_EQ(places.front(), (exeDir / ".." / "share" / "rollerrig").lexically_normal());
  const auto found = resourceDir();
  EXPECT_NE(std::find(places.begin(), places.end(), found), places.end()) << found;
  EXPECT_TRUE(std::filesystem::exists(found / "contact" / "whraila1_aar_wide_flange_132re.txt"));
}

TEST(ContactTable, MalformedTablesNameFileAndLine) {
  struct Case {
    const char* what;
    std::string text;
    const char* line;
    const char* reason;
  };
  const std::string row1 = "1 -0.01 16.49 7.1 16.47 7.1 0.05 0.05 -0.00005\n";
  const std::string row2 = "2  0.00 16.48 7.1 16.48 7.1 0.05 0.05 0\n";
  const std::string row3 = "3  0.01 16.47 7.1 16.49 7.1 0.05 0.05 0.00005\n";
  const Case cases[] = {
      {"gap in XW", row1 + row2 + "3 0.02 16.47 7.1 16.49 7.1 0.05 0.05 0.0001\n", "line 3",
       "step"},
      {"NaN", row1 + "2 0.00 nan 7.1 16.48 7.1 0.05 0.05 0\n" + row3, "line 2", "finite"},
      {"too few rows", "# header\n" + row1 + row2, "line 3", "at least 3"},
      {"ragged row", row1 + "2 0.00 16.48 7.1 16.48 7.1 0.05 0.05\n" + row3, "line 2", "9 columns"},
      {"non-numeric cell", row1 + row2 + "3 0.01 16.47 7.1 16,49 7.1 0.05 0.05 0\n", "line 3",
       "RL: '16,49' is not a number"},
      {"empty file", "", "line 1", "empty"},
      {"decreasing XW", row1 + row2 + "3 -0.01 16.47 7.1 16.49 7.1 0.05 0.05 0\n", "line 3",
       "strictly increasing"},
      {"zero radius", row1 + "\n" + "2 0.00 0 7.1 16.48 7.1 0.05 0.05 0\n" + row3, "line 3",
       "radii"},
      {"infinite angle", row1 + row2 + "3 0.01 16.47 7.1 16.49 7.1 inf 0.05 0\n", "line 3",
       "finite"},
  };
  for (const auto& c : cases) {
    const std::string message = parseError(c.text);
    ASSERT_FALSE(message.empty()) << c.what << " was accepted";
    EXPECT_NE(message.find("bad.txt"), std::string::npos) << c.what << ": " << message;
    EXPECT_NE(message.find(c.line), std::string::npos) << c.what << ": " << message;
    EXPECT_NE(message.find(c.reason), std::string::npos) << c.what << ": " << message;
  }
  EXPECT_EQ(parseError(kGoodRows), "");
  EXPECT_THROW(readContactTable("/nonexistent/table.txt"), InputError);
}

TEST(ContactTable, GeometryNeedsTheCentredPositionInsideTheTable) {
  const ContactTable t = parseContactTable(
      "1 0.1 16.5 7.1 16.4 7.1 0.05 0.05 0\n2 0.2 16.5 7.1 16.4 7.1 0.05 0.05 0\n"
      "3 0.3 16.5 7.1 16.4 7.1 0.05 0.05 0\n",
      "offset.txt");
  EXPECT_THROW(TableGeometry(t, thesis()), InputError);
}

TEST(TableGeometry, CentredWheelsetHasTheParameterSetsRadii) {
  const Parameters p = thesis();
  const GeometrySample s = corrected().at(0.0);
  ASSERT_EQ(s.status, GeometryStatus::Ok);
  EXPECT_NEAR(s.contact.left.wheel_radius, p.wheel_radius, 1e-15);
  EXPECT_NEAR(s.contact.right.wheel_radius, p.wheel_radius, 1e-15);
  EXPECT_NEAR(s.contact.left.roller_radius, p.roller_radius, 1e-15);
  EXPECT_NEAR(s.contact.right.roller_radius, p.roller_radius, 1e-15);
  EXPECT_NEAR(s.contact.left.contact_angle, 0.04995, 1e-12);
  EXPECT_NEAR(s.contact.roll_angle, 0.0, 1e-15);
}

TEST(TableGeometry, NodesGiveTheTableScaledToTheModel) {
  // XW = 0.30 in (row 151) and its mirror row 91 agree, so symmetrising leaves it as printed:
  // RL 16.49899, YL 7.12193, ML 0.04989, WR 0.000519; RR 16.46799, YR 7.12202, MR 0.04991.
  const Parameters p = thesis();
  const GeometrySample s = corrected().at(modelY(0.30));
  ASSERT_EQ(s.status, GeometryStatus::Ok);
  EXPECT_NEAR(s.contact.left.wheel_radius, 0.3 * kFt + (16.49899 - 16.48351) / 5 * kInch, 1e-12);
  EXPECT_NEAR(s.contact.right.wheel_radius, 0.3 * kFt + (16.46799 - 16.48351) / 5 * kInch, 1e-12);
  EXPECT_NEAR(s.contact.left.roller_radius, p.roller_radius + (7.12193 - 7.12197) / 5 * kInch,
              1e-12);
  EXPECT_NEAR(s.contact.right.roller_radius, p.roller_radius + (7.12202 - 7.12197) / 5 * kInch,
              1e-12);
  EXPECT_NEAR(s.contact.left.contact_angle, 0.04989, 1e-9);
  EXPECT_NEAR(s.contact.right.contact_angle, 0.04991, 1e-9);
  EXPECT_NEAR(s.contact.roll_angle, 0.000519, 1e-9);
  // Positive y moves towards the left flange: the left wheel rolls on the larger radius.
  EXPECT_GT(s.contact.left.wheel_radius, s.contact.right.wheel_radius);
}

TEST(TableGeometry, SymmetrisedRowsAverageTheMirrorPairs) {
  // Row 183 (XW 0.62) prints RL 16.51500 and its mirror row 59 RR 16.51550: the average.
  const TableGeometry g = corrected();
  EXPECT_TRUE(g.symmetrised());
  const GeometrySample s = g.at(modelY(0.62));
  EXPECT_NEAR(s.contact.left.wheel_radius, 0.3 * kFt + (16.51525 - 16.48351) / 5 * kInch, 1e-12);
}

TEST(TableGeometry, MirrorSymmetricInCorrectedMode) {
  const TableGeometry g = corrected();
  const double ymax = g.maxLateral();
  for (int i = 0; i <= 4000; ++i) {
    const double y = ymax * (-1.0 + i / 2000.0) * (1 - 1e-12);
    const GeometrySample a = g.at(y), b = g.at(-y);
    ASSERT_EQ(a.status, GeometryStatus::Ok) << y;
    ASSERT_EQ(b.status, GeometryStatus::Ok) << y;
    EXPECT_NEAR(a.contact.left.wheel_radius, b.contact.right.wheel_radius, 1e-14) << y;
    EXPECT_NEAR(a.contact.left.roller_radius, b.contact.right.roller_radius, 1e-14) << y;
    EXPECT_NEAR(a.contact.left.contact_angle, b.contact.right.contact_angle, 1e-12) << y;
    EXPECT_NEAR(a.contact.right.contact_angle, b.contact.left.contact_angle, 1e-12) << y;
    EXPECT_NEAR(a.contact.roll_angle, -b.contact.roll_angle, 1e-14) << y;
  }
}

TEST(TableGeometry, CorrectedModeIsContinuousAndRampsAcrossTheFlangeJump) {
  const TableGeometry g = corrected();
  // Across every node: a step of 1e-13 m (2e-11 in full size) changes nothing visibly.
  const ContactTable t = bundledContactTable();
  for (const auto& r : t.rows) {
    if (std::abs(r.xw) >= 1.2) continue;
    const GeometrySample a = g.at(modelY(r.xw) - 1e-13), b = g.at(modelY(r.xw) + 1e-13);
    EXPECT_NEAR(a.contact.left.contact_angle, b.contact.left.contact_angle, 1e-8) << r.xw;
    EXPECT_NEAR(a.contact.left.wheel_radius, b.contact.left.wheel_radius, 1e-11) << r.xw;
    EXPECT_NEAR(a.contact.right.roller_radius, b.contact.right.roller_radius, 1e-11) << r.xw;
  }
  // Between XW 0.68 and 0.69 the left contact angle climbs from 0.04990 to 0.70072 monotonically
  // and without overshoot, crossing the flange-contact threshold once.
  double previous = 0;
  int crossings = 0;
  for (int i = 0; i <= 100; ++i) {
    const double angle = g.at(modelY(0.68 + 0.0001 * i)).contact.left.contact_angle;
    EXPECT_GE(angle, 0.04990 - 1e-12);
    EXPECT_LE(angle, 0.70072 + 1e-12);
    if (i > 0) {
      EXPECT_GE(angle, previous - 1e-15);
      if (previous <= g.flangeContactAngle() && angle > g.flangeContactAngle()) ++crossings;
    }
    previous = angle;
  }
  EXPECT_EQ(crossings, 1);
  EXPECT_DOUBLE_EQ(g.flangeContactAngle(), 0.2);
}

TEST(TableGeometry, OutsideTheTableIsOutOfRangeNeverARead) {
  for (const TableGeometry& g : {corrected(), listing()}) {
    const double m = g.maxLateral();
    EXPECT_GT(m, 0);
    EXPECT_EQ(g.at(m).status, GeometryStatus::Ok) << g.describe();
    EXPECT_EQ(g.at(-m).status, GeometryStatus::Ok) << g.describe();
    for (double y :
         {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::quiet_NaN(), 2 * m, -2 * m, 1e300, -1e300,
          modelY(1.2) * (1 + 1e-9), modelY(-1.2) * (1 + 1e-9)})
      EXPECT_EQ(g.at(y).status, GeometryStatus::OutOfRange) << y << " " << g.describe();
  }
  // The corrected mode reaches the last row; the listing, reading two rows ahead, stops at the
  // second last (XW 1.19 in) on the positive side.
  EXPECT_NEAR(corrected().maxLateral(), modelY(1.2), 1e-15);
  EXPECT_NEAR(listing().maxLateral(), modelY(1.19), 1e-15);
  EXPECT_EQ(listing().at(modelY(1.195)).status, GeometryStatus::OutOfRange);
  EXPECT_EQ(corrected().at(modelY(1.195)).status, GeometryStatus::Ok);
}

TEST(TableGeometry, ListingModeReproducesThePrintedInterp) {
  const TableGeometry g = listing();
  // Hand computation of the printed INTERP at XW = 0.655 in on rows 186-188 (0.65, 0.66, 0.67):
  // RL 16.51698, 16.51749, 16.51799. Printed: F = F0 + B1 (z - z0) + B2 (z - z0)(z - z1) with
  // B1 = (F1 - F0)/(-0.01) = -0.051 and B2 = ((F2 - F1)/(-0.01) - (F1 - F0)/(-0.01))/(-0.02)
  // = -0.05, so F = 16.51698 - 0.000255 + 0.00000125 = 16.51672625 (the correct quadratic gives
  // 16.51723625). R(1) = F/60 + 0.3033/12 ft.
  GeometrySample s = g.at(modelY(0.655));
  ASSERT_EQ(s.status, GeometryStatus::Ok);
  EXPECT_NEAR(s.contact.left.wheel_radius, (16.51672625 / 60 + 0.3033 / 12) * kFt, 1e-12);
  // ML 0.04991, 0.04991, 0.04990: B1 = 0, B2 = -0.00001/0.01/0.02 = -0.05:
  // F = 0.04991 + (-0.05)(0.005)(-0.005) = 0.04991125.
  EXPECT_NEAR(s.contact.left.contact_angle, 0.04991125, 1e-12);
  // YL 7.12193, 7.12194, 7.12195 (linear: B2 = 0): F = 7.12193 - 0.00001 * 0.5 = 7.121925;
  // RR(1) = F (6.475/7.125) 1.00363/12 ft (the listing's constants are single precision).
  EXPECT_NEAR(s.contact.left.roller_radius / ((7.121925 * 6.475 / 7.125 * 1.00363 / 12) * kFt), 1.0,
              1e-7);

  // XW = -0.255 in: LOW = -0.255*100 + 121 = 95.5 -> 95, rows 95-97 (-0.26, -0.25, -0.24).
  // WR -0.000450, -0.000433, -0.000415: B1 = -0.0017, B2 = ((-0.0018) - (-0.0017))/(-0.02)... in
  // full: (F2-F1)/(-0.01) = -0.0018, (F1-F0)/(-0.01) = -0.0017, B2 = (-0.0018 + 0.0017)/(-0.02)
  // = 0.005; F = -0.000450 - 0.0017 (0.005) + 0.005 (0.005)(-0.005) = -0.000458625.
  s = g.at(modelY(-0.255));
  ASSERT_EQ(s.status, GeometryStatus::Ok);
  EXPECT_NEAR(s.contact.roll_angle, -0.000458625, 1e-13);
  // MR 0.05003, 0.05003, 0.05004: B1 = 0, B2 = (-0.001 - 0)/(-0.02) = 0.05:
  // F = 0.05003 + 0.05 (0.005)(-0.005) = 0.05002875.
  EXPECT_NEAR(s.contact.right.contact_angle, 0.05002875, 1e-12);

  // A node hit exactly takes the row itself (R = 16.48351/60 + 0.3033/12 = 0.30000017 ft).
  s = g.at(0.0);
  EXPECT_NEAR(s.contact.left.wheel_radius, (16.48351 / 60 + 0.3033 / 12) * kFt, 1e-15);
  EXPECT_NEAR(s.contact.right.roller_radius / ((7.12197 * 6.475 / 7.125 * 1.00363 / 12) * kFt), 1.0,
              1e-7);
}

TEST(TableGeometry, ListingInterpJumpsAtNodesWhereTheCorrectedOneIsContinuous) {
  // Just below XW = 0.66 the printed quadratic on rows 0.65..0.67 gives about 2 F0 - F1 for RL,
  // 16.51647, while just above it (rows 0.66..0.68) it gives F0 = 16.51749: a jump of
  // 2 (F1 - F0) = 0.00102 in full size, 0.0002 in at model scale.
  const TableGeometry l = listing(), c = corrected();
  const double below = l.at(modelY(0.66) * (1 - 1e-9)).contact.left.wheel_radius;
  const double at = l.at(modelY(0.66) * (1 + 1e-9)).contact.left.wheel_radius;
  EXPECT_NEAR((at - below) / kFt * 60, 2 * (16.51749 - 16.51698), 1e-5);
  const double cb = c.at(modelY(0.66) * (1 - 1e-9)).contact.left.wheel_radius;
  EXPECT_NEAR(c.at(modelY(0.66)).contact.left.wheel_radius, cb, 1e-12);
}

TEST(TableGeometry, AnyUniformTableInEitherMode) {
  // Five rows, step 0.5 in, RL linear in XW: the corrected interpolation is exact on a line, and
  // the listing's LOW formula generalises to X/step + 1 - XW(1)/step.
  std::string text;
  for (int i = 0; i < 5; ++i) {
    const double x = -1.0 + 0.5 * i;
    text += std::to_string(i + 1) + " " + std::to_string(x) + " " + std::to_string(16.5 - 0.1 * x) +
            " 7.1 " + std::to_string(16.5 + 0.1 * x) + " 7.1 0.05 0.05 " +
            std::to_string(0.001 * x) + "\n";
  }
  const ContactTable t = parseContactTable(text, "coarse.txt");
  EXPECT_DOUBLE_EQ(t.step(), 0.5);
  const TableGeometry g(t, thesis());
  const GeometrySample s = g.at(modelY(0.3));
  EXPECT_NEAR(s.contact.left.wheel_radius, 0.3 * kFt + 0.1 * 0.3 / 5 * kInch, 1e-14);
  EXPECT_NEAR(s.contact.roll_angle, 0.0003, 1e-15);
  const TableGeometry l(t, thesis(), {.mode = ContactTableMode::ThesisListing});
  // x = 0.3 in: LOW -> row at 0.0; B1 = -(0.05)/0.5 = -0.1, B2 = 0: F = 16.5 - 0.1 * 0.3.
  EXPECT_NEAR(l.at(modelY(0.3)).contact.left.wheel_radius, ((16.5 - 0.03) / 60 + 0.3033 / 12) * kFt,
              1e-12);
}

TEST(MonotoneCubic, ExactOnLinesMonotoneOnStepsC1AtNodes) {
  const MonotoneCubic line(-1.0, 0.25, {3.0, 3.5, 4.0, 4.5, 5.0});
  for (double x = -1.0; x <= 0.0; x += 0.01) EXPECT_NEAR(line(x), 5.0 + 2.0 * x, 1e-13);
  const MonotoneCubic step(0.0, 1.0, {0, 0, 0, 1, 1, 1});
  double prev = -1;
  for (double x = 0; x <= 5.0; x += 0.001) {
    const double v = step(x);
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
    EXPECT_GE(v, prev - 1e-15);
    prev = v;
  }
  const MonotoneCubic wiggly(0.0, 0.5, {1.0, 1.3, 1.1, 1.8, 2.6, 2.0});
  for (int k = 1; k < 5; ++k) {
    const double x = 0.5 * k;
    EXPECT_NEAR(wiggly.derivative(x - 1e-9), wiggly.derivative(x + 1e-9), 1e-6) << x;
    EXPECT_NEAR(wiggly(x - 1e-12), wiggly(x + 1e-12), 1e-10) << x;
  }
  // The harmonic mean of the neighbouring slopes (Fritsch-Butland) at node 3: slopes 1.4, 1.6.
  EXPECT_NEAR(wiggly.derivative(1.5), 2.0 / (1 / 1.4 + 1 / 1.6), 1e-9);
  // A local extremum keeps a zero derivative.
  EXPECT_NEAR(wiggly.derivative(0.5), 0.0, 1e-12);
}

TEST(MonotoneCubicColumns, AreTheSeparateInterpolantsEvaluatedTogether) {
  // TableGeometry evaluates its seven columns through one MonotoneCubicColumns; each value must
  // be its column's MonotoneCubic value (the same expression: equal to the last bit or two).
  const std::vector<MonotoneCubic> cols{MonotoneCubic(-1.0, 0.25, {3.0, 3.5, 4.0, 4.5, 5.0}),
                                        MonotoneCubic(-1.0, 0.25, {0, 0, 1, 1, 1}),
                                        MonotoneCubic(-1.0, 0.25, {1.0, 1.3, 1.1, 1.8, 2.6})};
  const MonotoneCubicColumns packed(cols);
  ASSERT_EQ(packed.columns(), 3u);
  for (int i = 0; i <= 1000; ++i) {
    const double x = -1.0 + i / 1000.0;
    double v[3];
    packed(x, v);
    for (std::size_t j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(v[j], cols[j](x)) << x << " " << j;
  }
  EXPECT_THROW(MonotoneCubicColumns(
                   {MonotoneCubic(0.0, 1.0, {1, 2, 3}), MonotoneCubic(0.0, 0.5, {1, 2, 3})}),
               std::invalid_argument);
  // The contact table through it: the centred wheel's angle as the thesis table has it.
  const TableGeometry g(bundledContactTable(), thesisParameterSet().values);
  EXPECT_NEAR(g.at(0.0).contact.left.contact_angle, 0.04995, 1e-12);
}
