// What the import dialog previews: the first lines of a file (never the whole of it: a prefix of
// at most kPreviewBytes and kPreviewLines, read once), their cells as core's text layer splits
// them, and the recording core's reader makes of them with the mapping being edited, so the
// dialog shows core's own verdict (and message) before the worker reads the whole file.
#pragma once

#include <QString>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/recording_loader.hpp"
#include "rrw/recording_text.hpp"

namespace rrw::ui {

inline constexpr std::size_t kPreviewBytes = std::size_t{2} << 20;  // 2 MiB
inline constexpr int kPreviewLines = 20'000;  // enough for 100 s at 200 Hz; parsed in ~ms
inline constexpr int kPreviewTableRows = 200;

struct PreviewSource {
  QString path;
  std::string text;  // the first lines, cut at a line end
  std::uint64_t fileBytes = 0;
  int lines = 0;  // lines in `text`
  bool truncated = false;  // the file goes on past `text`
  QString error;  // the file cannot be opened
};
// Reads at most `maxBytes` and `maxLines` lines from the start of `path`.
PreviewSource readPreviewSource(const QString& path, std::size_t maxBytes = kPreviewBytes,
                                int maxLines = kPreviewLines);

struct PreviewTable {
  TextLayout layout;  // delimiter, header, column names, comments
  std::vector<std::vector<double>> rows;  // the first rows' cells
  std::vector<std::uint64_t> lines;  // their line numbers in the file
  std::uint64_t skipped = 0;  // bad lines among them (left out)
  QString error;  // core's message when the text cannot be split
  // The column's name: the header's, else "column N" (1-based).
  QString columnName(int index) const;
};
// Splits the first `maxRows` data rows with `options` (bad lines are skipped and counted).
PreviewTable previewTable(const PreviewSource& source, TextReadOptions options,
                          int maxRows = kPreviewTableRows);

struct PreviewRecording {
  std::optional<Recording> recording;  // x, yaw, warp of the first lines
  QString error;  // core's message (file:line: column ...)
};
// Runs the reader `request` resolves to on the source's lines.
PreviewRecording previewRecording(const PreviewSource& source,
                                  const RecordingImportRequest& request);

}  // namespace rrw::ui
