#include "recording_reader_common.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace rrw::detail {

OpenFile openRecordingFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path.string() + ": is a directory, not a recording file");
  OpenFile f;
  f.stream.open(path, std::ios::binary);
  if (!f.stream) throw InputError(path.string() + ": cannot open (" + std::strerror(errno) + ")");
  const auto size = std::filesystem::file_size(path, ec);
  f.size = ec ? 0 : static_cast<std::uint64_t>(size);
  return f;
}

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::optional<RowProblem> checkTime(double t, const std::vector<double>& times, int column) {
  if (times.empty() || t > times.back()) return std::nullopt;
  return RowProblem{column, "time " + formatNumber(t) +
                                (t == times.back() ? " repeats the previous row's time"
                                                   : " is before the previous row's " +
                                                         formatNumber(times.back())) +
                                ": time must increase"};
}

}  // namespace rrw::detail
