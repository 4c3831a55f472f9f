// The delimited-text layer under every recording reader: detects the delimiter and the header,
// skips '#' comments and blank lines, converts cells to numbers and streams rows to a sink, so
// that a reader keeps only the doubles it needs (memory proportional to the data, not the text).
//
// Why not a packaged CSV library: fast-cpp-csv-parser (libfccp-dev) fixes the column count and
// the delimiter at compile time and cannot split on runs of whitespace (the thesis programs'
// FORMAT(4X,F10.7,4X,F15.7) output); libcsv (libcsv-dev) takes a run-time delimiter but knows
// neither comments nor whitespace runs, and its callbacks lose the line number once quotes span
// lines. Either would need a line splitter of our own in front of it; at that point the cell
// splitting left to the library is a few lines, so this layer owns all of it.
#pragma once

#include <cstdint>
#include <functional>
#include <istream>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rrw/parameters.hpp"

namespace rrw {

enum class Delimiter { Auto, Comma, Tab, Semicolon, Whitespace };
enum class HeaderMode { Auto, Present, Absent };
// Fail: the first bad line ends the read with its message. Skip: bad lines are left out and
// counted in SkipReport (never silently: every reader returns the report).
enum class BadLinePolicy { Fail, Skip };

std::string_view delimiterName(Delimiter d);  // "auto", "comma", "tab", "semicolon", "whitespace"
// Parses a name delimiterName gives; false when it is none of them.
bool parseDelimiter(std::string_view text, Delimiter& out);

// A problem in a file, located by file, 1-based line and 1-based column (0 = the whole line or
// file). what() reads "FILE:LINE: column C (NAME): MESSAGE".
class RecordingError : public InputError {
 public:
  RecordingError(std::string file, std::uint64_t line, int column, std::string column_name,
                 std::string message);
  const std::string& file() const { return file_; }
  std::uint64_t line() const { return line_; }
  int column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  std::uint64_t line_;
  int column_;
  std::string message_;
};

struct ReadProgress {
  std::uint64_t bytes_done = 0;
  std::uint64_t bytes_total = 0;  // 0 when unknown (a stream)
  std::uint64_t rows = 0;  // data rows accepted so far
};
// Called about every MiB of input and once at the end; returning false cancels the read. It runs
// on the reading thread: a GUI worker posts the numbers on, it never touches widgets here.
using ReadProgressCallback = std::function<bool(const ReadProgress&)>;

struct SkippedLine {
  std::uint64_t line = 0;
  int column = 0;
  std::string message;
};
struct SkipReport {
  static constexpr std::size_t kDetailsKept = 20;
  std::uint64_t count = 0;  // every skipped line
  std::vector<SkippedLine> first;  // the first kDetailsKept of them, in file order
};

struct TextReadOptions {
  Delimiter delimiter = Delimiter::Auto;
  HeaderMode header = HeaderMode::Auto;
  BadLinePolicy bad_lines = BadLinePolicy::Fail;
};

// What the reader found before the first data row.
struct TextLayout {
  Delimiter delimiter = Delimiter::Comma;
  bool has_header = false;
  std::uint64_t header_line = 0;  // 0 without a header
  std::vector<std::string> column_names;  // header cells, or empty without a header
  int columns = 0;  // cells per row
  std::vector<std::string> comments;  // '#' lines before the data, '#' and one space removed
  std::uint64_t estimated_rows = 0;  // from the size hint and the first lines (for reserve)
};

// A reader's verdict on a row it cannot use (its column is 1-based, 0 for the whole row).
struct RowProblem {
  int column = 0;
  std::string message;
};
// Receives the layout once, before any row; throws RecordingError/InputError to stop (for
// example when a column the reader needs is missing).
using LayoutSink = std::function<void(const TextLayout&)>;
// Where a data row is: its line in the file and its 0-based place among the data rows, bad ones
// included (so a file timed by a sample rate keeps its clock across a skipped line).
struct RowPosition {
  std::uint64_t line = 0;
  std::uint64_t data_row = 0;
};
// Receives each data row's cells as finite numbers; returns a problem to reject the row, which
// the BadLinePolicy then fails on or skips.
using RowSink =
    std::function<std::optional<RowProblem>(const RowPosition& at, std::span<const double> cells)>;

struct TextReadResult {
  TextLayout layout;
  SkipReport skipped;
  std::uint64_t rows = 0;  // rows the sink accepted
  bool cancelled = false;
};

// Reads `in` to the end. `origin` names the file in messages; `size_hint` (bytes, 0 if unknown)
// feeds progress and the row estimate. Throws RecordingError on an empty file, a file without
// data rows, an undetectable delimiter, a NUL byte, a line over 1 MiB, and (under Fail) on the
// first bad line; cancellation is reported, not thrown.
TextReadResult readDelimitedText(std::istream& in, std::string_view origin, std::uint64_t size_hint,
                                 const TextReadOptions& options, const LayoutSink& on_layout,
                                 const RowSink& on_row, const ReadProgressCallback& progress = {});

// One cell as a number: optional sign, decimal or exponent form (Fortran's D exponent too).
// Returns the reason it is not a finite number, or nothing on success.
std::optional<std::string> parseNumberCell(std::string_view cell, double& out);

}  // namespace rrw
