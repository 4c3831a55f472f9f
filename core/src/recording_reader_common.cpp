#include "recording_reader_common.hpp"

#include "rrw/file_input.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace rrw::detail {

namespace {
bool sameIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

}  // namespace

int resolveColumn(const ColumnRef& ref, const TextLayout& layout, const std::string& file,
                  const std::string& what, const std::string& chooser) {
  if (ref.index > 0) {
    if (ref.index > layout.columns)
      throw RecordingError(file, layout.header_line, 0, "",
                           chooser + " puts " + what + " in column " + std::to_string(ref.index) +
                               " but rows have " + std::to_string(layout.columns) + " columns");
    return ref.index - 1;
  }
  if (!layout.has_header)
    throw RecordingError(file, 0, 0, "",
                         chooser + " names " + what + " '" + ref.name +
                             "' but the file has no header row; give its position instead");
  int found = -1;
  for (int pass = 0; pass < 2 && found < 0; ++pass)
    for (std::size_t i = 0; i < layout.column_names.size(); ++i) {
      const bool match = pass == 0 ? layout.column_names[i] == ref.name
                                   : sameIgnoringCase(layout.column_names[i], ref.name);
      if (match) {
        found = static_cast<int>(i);
        break;
      }
    }
  if (found < 0) {
    std::string names;
    for (const auto& n : layout.column_names) names += (names.empty() ? "'" : ", '") + n + "'";
    throw RecordingError(
        file, layout.header_line, 0, "",
        "no column '" + ref.name + "' for " + what + " (the header has " + names + ")");
  }
  return found;
}

OpenFile openRecordingFile(const std::filesystem::path& path) {
  requireRegularFile(path, "a recording file");
  std::error_code ec;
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
