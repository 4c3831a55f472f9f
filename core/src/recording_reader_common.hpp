// Pieces every recording reader shares: opening a file, reserving columns, the time check.
#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>

#include "rrw/recording_data.hpp"
#include "rrw/recording_profile.hpp"

namespace rrw::detail {

struct OpenFile {
  std::ifstream stream;
  std::uint64_t size = 0;
};

// Throws InputError naming the path when it is missing, a directory or unreadable.
OpenFile openRecordingFile(const std::filesystem::path& path);

// Reserves `columns` vectors for about the estimated rows, so a large file grows them once; the
// cap keeps a wrong estimate (long first lines, short later ones) from over-reserving much.
inline void reserveColumns(Recording& r, const TextLayout& layout, bool channels[3]) {
  const auto rows = static_cast<std::size_t>(std::min<std::uint64_t>(
      layout.estimated_rows + layout.estimated_rows / 16 + 16, std::uint64_t{1} << 28));
  r.t.reserve(rows);
  for (int c = 0; c < 3; ++c)
    if (channels[c]) r.channels[static_cast<std::size_t>(c)].reserve(rows);
}

// Moves what the text reader learned about the file (comments, delimiter, header, skipped lines)
// into the recording: the same for every reader.
inline void takeTextLayout(Recording& r, TextReadResult&& res) {
  r.comments = std::move(res.layout.comments);
  r.delimiter = res.layout.delimiter;
  r.had_header = res.layout.has_header;
  r.skipped = std::move(res.skipped);
}

// The problem with time `t` after the last of `times` (none when it increases).
std::optional<RowProblem> checkTime(double t, const std::vector<double>& times, int column);

std::string formatNumber(double v);

// The 0-based cell index `ref` names in `layout` (a 1-based position, or a header name, exact
// first and then ignoring case); RecordingError naming `what` and `chooser` (who asked for it:
// "the profile") when the file lacks it.
int resolveColumn(const ColumnRef& ref, const TextLayout& layout, const std::string& file,
                  const std::string& what, const std::string& chooser = "the profile");

}  // namespace rrw::detail
