#include "rrw/recording_speed.hpp"

#include <cmath>
#include <regex>

namespace rrw {

std::optional<double> recordingSpeedFromComments(const std::vector<std::string>& comments) {
  static const std::regex kSpeed(
      R"(speed\s*[=:]?\s*([-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*(ft/s|fps|m/s|km/h|mph)\b)",
      std::regex::icase);
  for (const std::string& line : comments) {
    std::smatch m;
    if (!std::regex_search(line, m, kSpeed)) continue;
    const double v = std::stod(m[1].str());
    std::string unit = m[2].str();
    for (char& c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    double factor = 1;  // m/s
    if (unit == "ft/s" || unit == "fps")
      factor = 0.3048;
    else if (unit == "km/h")
      factor = 1 / 3.6;
    else if (unit == "mph")
      factor = 0.44704;
    const double si = v * factor;
    if (std::isfinite(si) && si > 0) return si;
  }
  return std::nullopt;
}

}  // namespace rrw
