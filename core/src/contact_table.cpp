// Parsing and validation of WHRAILA1 contact tables (format in contact_table.hpp).
#include "rrw/contact_table.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "rrw/parameters.hpp"  // InputError
#include "rrw/resources.hpp"

namespace rrw {
namespace {

constexpr std::array<std::string_view, 9> kColumnNames = {"I",  "XW", "RR", "YR", "RL",
                                                          "YL", "MR", "ML", "WR"};

[[noreturn]] void fail(const std::string& source, int line, const std::string& what) {
  throw InputError("contact table " + source + ", line " + std::to_string(line) + ": " + what);
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> fields(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

double number(std::string_view text, std::size_t column, const std::string& source, int line) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  const std::string name(kColumnNames[column]);
  if (ec != std::errc() || end != text.data() + text.size())
    fail(source, line, "column " + name + ": '" + std::string(text) + "' is not a number");
  if (!std::isfinite(v))
    fail(source, line, "column " + name + ": '" + std::string(text) + "' is not a finite number");
  return v;
}

ContactTableRow parseRow(std::string_view text, const std::string& source, int line) {
  const auto cells = fields(text);
  if (cells.size() != kColumnNames.size())
    fail(source, line,
         "expected 9 columns (I XW RR YR RL YL MR ML WR), found " + std::to_string(cells.size()));
  std::array<double, 9> v{};
  for (std::size_t c = 0; c < cells.size(); ++c) v[c] = number(cells[c], c, source, line);
  if (v[0] != std::floor(v[0])) fail(source, line, "row number I is not a whole number");
  ContactTableRow row{v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], line};
  if (!(row.rr > 0) || !(row.rl > 0)) fail(source, line, "rolling radii RR and RL must be > 0");
  constexpr double kRightAngle = std::numbers::pi / 2;
  if (!(std::abs(row.mr) < kRightAngle) || !(std::abs(row.ml) < kRightAngle))
    fail(source, line, "contact angles MR and ML must lie within (-pi/2, pi/2) rad");
  return row;
}

// Strictly increasing, uniform XW: each step must be positive and within 1% of the first (print
// rounding of the XW column moves a step by far less; a missing row doubles it).
void checkGrid(const std::vector<ContactTableRow>& rows, const std::string& source) {
  const double first_step = rows[1].xw - rows[0].xw;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double step = rows[i].xw - rows[i - 1].xw;
    if (!(step > 0))
      fail(source, rows[i].line,
           "XW is not strictly increasing (" + std::to_string(rows[i].xw) + " after " +
               std::to_string(rows[i - 1].xw) + ")");
    if (std::abs(step - first_step) > 0.01 * first_step)
      fail(source, rows[i].line,
           "XW step " + std::to_string(step) + " differs from the table's step " +
               std::to_string(first_step) + " (a gap or uneven spacing; the step must be uniform)");
  }
}

}  // namespace

double ContactTable::step() const {
  if (rows.size() < 2) return 0;
  return (rows.back().xw - rows.front().xw) / static_cast<double>(rows.size() - 1);
}

ContactTable parseContactTable(std::string_view text, std::string source) {
  ContactTable table;
  table.source = std::move(source);
  int line = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view content = trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++line;
    if (content.empty() || content.front() == '#') continue;
    table.rows.push_back(parseRow(content, table.source, line));
  }
  constexpr std::size_t kMinRows = 3;
  if (table.rows.size() < kMinRows)
    fail(table.source, std::max(line, 1),
         (text.empty() ? std::string("the file is empty: ") : std::string()) + "only " +
             std::to_string(table.rows.size()) + " data rows, at least 3 are needed");
  checkGrid(table.rows, table.source);
  return table;
}

ContactTable readContactTable(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("contact table " + path.string() + ": cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError("contact table " + path.string() + ": read error");
  return parseContactTable(text.str(), path.string());
}

ContactTable bundledContactTable() { return readContactTable(resourcePath(kBundledContactTable)); }

}  // namespace rrw
