#include "rrw/recording_speed.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>

namespace rrw {
namespace {

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool startsWithNoCase(std::string_view s, std::size_t at, std::string_view word) {
  if (s.size() - at < word.size()) return false;
  for (std::size_t i = 0; i < word.size(); ++i)
    if (lower(s[at + i]) != word[i]) return false;
  return true;
}

bool isWordChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

std::size_t skipBlanks(std::string_view s, std::size_t at) {
  while (at < s.size() && (s[at] == ' ' || s[at] == '\t')) ++at;
  return at;
}

struct Unit {
  std::string_view name;
  double to_si;
};
constexpr std::array<Unit, 5> kUnits = {
    {{"ft/s", 0.3048}, {"fps", 0.3048}, {"m/s", 1.0}, {"km/h", 1 / 3.6}, {"mph", 0.44704}}};

// One "speed" at `at` in `line`: the number and unit after it, if they are there.
struct Match {
  bool found = false;
  double value = 0;
  bool outOfRange = false;
  double to_si = 1;
  std::string_view text;  // the number as written
};

Match matchAt(std::string_view line, std::size_t at) {
  std::size_t i = skipBlanks(line, at + 5);
  if (i < line.size() && (line[i] == '=' || line[i] == ':')) i = skipBlanks(line, i + 1);
  const std::size_t numberStart = i;
  if (i < line.size() && line[i] == '+') ++i;  // from_chars takes '-' but not '+'
  // The number must start with a digit, a point or a sign (no "inf" or "nan" words).
  const std::size_t digits = i < line.size() && line[i] == '-' ? i + 1 : i;
  if (digits >= line.size() ||
      !((line[digits] >= '0' && line[digits] <= '9') || line[digits] == '.'))
    return {};
  double value = 0;
  const auto [end, ec] = std::from_chars(line.data() + i, line.data() + line.size(), value);
  if (ec == std::errc::invalid_argument) return {};
  Match m;
  m.outOfRange = ec == std::errc::result_out_of_range;
  m.value = value;
  const std::size_t numberEnd = static_cast<std::size_t>(end - line.data());
  m.text = line.substr(numberStart, numberEnd - numberStart);
  const std::size_t u = skipBlanks(line, numberEnd);
  for (const Unit& unit : kUnits) {
    if (!startsWithNoCase(line, u, unit.name)) continue;
    const std::size_t after = u + unit.name.size();
    if (after < line.size() && isWordChar(line[after])) continue;  // "fpsx" is not a unit
    m.found = true;
    m.to_si = unit.to_si;
    return m;
  }
  return {};
}

}  // namespace

CommentSpeed speedFromComments(const std::vector<std::string>& comments) {
  CommentSpeed result;
  for (std::size_t n = 0; n < comments.size(); ++n) {
    const std::string_view line = comments[n];
    for (std::size_t at = 0; at + 5 <= line.size(); ++at) {
      if (!startsWithNoCase(line, at, "speed")) continue;
      const Match m = matchAt(line, at);
      if (!m.found) continue;
      const double si = m.value * m.to_si;
      if (!m.outOfRange && std::isfinite(si) && si > 0) {
        result.speed = si;
        return result;
      }
      if (result.problem.empty())
        result.problem =
            "comment " + std::to_string(n + 1) + ": speed " + std::string(m.text) +
            (m.outOfRange || !std::isfinite(si) ? " is out of range" : " is not a positive speed");
    }
  }
  return result;
}

std::optional<double> recordingSpeedFromComments(const std::vector<std::string>& comments) {
  return speedFromComments(comments).speed;
}

}  // namespace rrw
