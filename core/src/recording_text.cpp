#include "rrw/recording_text.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>

namespace rrw {
namespace {

constexpr std::size_t kChunk = std::size_t{1} << 20;
constexpr std::size_t kMaxLine = std::size_t{1} << 20;
// Enough lines to see past a header and a few odd rows, few enough to keep as strings.
constexpr std::size_t kSampleLines = 64;

// A cell or line quoted in a message: bounded, with control bytes made visible, so that a binary
// file gives a readable message.
std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < s.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    out += (c < 0x20 || c == 0x7f) ? '?' : static_cast<char>(c);
  }
  if (s.size() > kMax) out += "...";
  return out + "'";
}

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

// Splits input into lines without holding more than one chunk plus one line. A returned view
// stays valid until the next call.
class LineSource {
 public:
  // `size_hint` (0 if unknown) keeps a small file from paying for a whole chunk's buffer.
  LineSource(std::istream& in, std::string_view origin, std::uint64_t size_hint)
      : in_(in), origin_(origin), hint_(size_hint) {}

  // The next line without '\n' (and a '\r' before it); false at the end of input.
  bool next(std::string_view& line, bool& terminated) {
    for (;;) {
      const std::size_t nl = buf_.find('\n', scan_);
      if (nl != std::string::npos) {
        line = std::string_view(buf_).substr(pos_, nl - pos_);
        pos_ = nl + 1;
        scan_ = pos_;
        terminated = true;
        return finish(line);
      }
      scan_ = buf_.size();
      if (buf_.size() - pos_ > kMaxLine)
        throw RecordingError(origin_, number_ + 1, 0, "",
                             "line is longer than 1 MiB: not a delimited text file?");
      if (eof_) {
        if (pos_ >= buf_.size()) return false;
        line = std::string_view(buf_).substr(pos_);
        pos_ = buf_.size();
        terminated = false;
        return finish(line);
      }
      fill();
    }
  }
  std::uint64_t lineNumber() const { return number_; }
  std::uint64_t bytesDone() const { return consumed_ + pos_; }

 private:
  void fill() {
    consumed_ += pos_;
    buf_.erase(0, pos_);
    scan_ -= pos_;
    pos_ = 0;
    const std::size_t old = buf_.size();
    const std::uint64_t left = hint_ > consumed_ + old ? hint_ - consumed_ - old : 0;
    // One byte beyond the hint sees the end of the input in the same read.
    const std::size_t want =
        hint_ > 0 ? static_cast<std::size_t>(std::clamp<std::uint64_t>(left + 1, 4096, kChunk))
                  : kChunk;
    buf_.resize(old + want);
    in_.read(buf_.data() + old, static_cast<std::streamsize>(want));
    const auto got = static_cast<std::size_t>(in_.gcount());
    buf_.resize(old + got);
    if (got < want) {
      if (in_.bad()) throw RecordingError(origin_, 0, 0, "", "read error");
      eof_ = true;
    }
  }
  bool finish(std::string_view& line) {
    ++number_;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (number_ == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // UTF-8 BOM
    if (std::memchr(line.data(), '\0', line.size()) != nullptr)
      throw RecordingError(origin_, number_, 0, "", "contains a NUL byte: not a text file");
    return true;
  }

  std::istream& in_;
  std::string origin_;
  std::string buf_;
  std::size_t pos_ = 0, scan_ = 0;
  std::uint64_t hint_ = 0, consumed_ = 0, number_ = 0;
  bool eof_ = false;
};

// Splits one line into cells. A cell may be double-quoted (a "" inside stands for one quote and
// the delimiter is literal inside); the view then excludes the quotes but keeps "" doubled.
// A delimiter at the very end of the line does not start a further (empty) cell, since several
// data loggers end every row with one.
std::optional<RowProblem> splitCells(std::string_view line, Delimiter d,
                                     std::vector<std::string_view>& cells) {
  cells.clear();
  const char sep = d == Delimiter::Comma       ? ','
                   : d == Delimiter::Tab       ? '\t'
                   : d == Delimiter::Semicolon ? ';'
                                               : ' ';
  const bool ws = d == Delimiter::Whitespace;
  auto blank = [&](char c) { return isBlank(c) && !(c == '\t' && sep == '\t'); };
  const std::size_t n = line.size();
  std::size_t i = 0;
  if (ws) {
    while (i < n && isBlank(line[i])) ++i;
    if (i == n) return std::nullopt;
  }
  for (;;) {
    while (i < n && blank(line[i])) ++i;
    const int column = static_cast<int>(cells.size()) + 1;
    if (i < n && line[i] == '"') {
      std::size_t j = i + 1;
      while (j < n) {
        if (line[j] == '"') {
          if (j + 1 < n && line[j + 1] == '"') {
            j += 2;
            continue;
          }
          break;
        }
        ++j;
      }
      if (j >= n) return RowProblem{column, "quote opened but not closed on this line"};
      cells.push_back(line.substr(i + 1, j - i - 1));
      i = j + 1;
      while (i < n && blank(line[i])) ++i;
      if (i < n && !(ws ? isBlank(line[i]) : line[i] == sep))
        return RowProblem{column, "text after the closing quote"};
    } else {
      std::size_t j = i;
      while (j < n && !(ws ? isBlank(line[j]) : line[j] == sep)) ++j;
      cells.push_back(trim(line.substr(i, j - i)));
      i = j;
    }
    if (ws) {
      while (i < n && isBlank(line[i])) ++i;
      if (i == n) return std::nullopt;
      continue;
    }
    if (i >= n) return std::nullopt;
    ++i;  // past the delimiter
    if (trim(line.substr(i)).empty()) return std::nullopt;
  }
}

bool allNumeric(const std::vector<std::string_view>& cells) {
  double v;
  return std::all_of(cells.begin(), cells.end(),
                     [&](std::string_view c) { return !parseNumberCell(c, v); });
}

struct SampleLine {
  std::uint64_t number;
  std::string text;
};

bool isCommentOrBlank(std::string_view line, bool& comment) {
  const std::string_view t = trim(line);
  comment = !t.empty() && t.front() == '#';
  return t.empty() || comment;
}

std::string commentText(std::string_view line) {
  std::string_view t = trim(line);
  t.remove_prefix(1);
  if (!t.empty() && t.front() == ' ') t.remove_prefix(1);
  return std::string(t);
}

std::string unescapeQuotes(std::string_view cell) {
  std::string out;
  for (std::size_t i = 0; i < cell.size(); ++i) {
    out += cell[i];
    if (cell[i] == '"' && i + 1 < cell.size() && cell[i + 1] == '"') ++i;
  }
  return out;
}

// Chooses the delimiter that turns the most sampled lines into rows of numbers of one length;
// ties go to the order tab, comma, semicolon, whitespace (the most specific first).
Delimiter detectDelimiter(const std::vector<SampleLine>& sample, HeaderMode mode) {
  constexpr std::array<Delimiter, 4> kOrder{Delimiter::Tab, Delimiter::Comma, Delimiter::Semicolon,
                                            Delimiter::Whitespace};
  Delimiter best = Delimiter::Whitespace;
  long bestScore = -1;
  std::vector<std::string_view> cells;
  for (Delimiter d : kOrder) {
    if (splitCells(sample.front().text, d, cells)) continue;
    const std::size_t headerCells = cells.size();
    const bool header =
        mode == HeaderMode::Present || (mode == HeaderMode::Auto && !allNumeric(cells));
    const std::size_t start = header ? 1 : 0;
    long score = 0;
    if (start >= sample.size()) {
      score = static_cast<long>(headerCells);  // a header alone: the split with most names
    } else {
      std::size_t width = 0;
      long rows = 0;
      for (std::size_t i = start; i < sample.size(); ++i) {
        if (splitCells(sample[i].text, d, cells)) continue;
        if (width == 0) width = cells.size();
        if (cells.size() == width && allNumeric(cells)) ++rows;
      }
      // Rows of numbers first, then a header of the same width, then more columns.
      score = rows * 4 + ((!header || headerCells == width) ? 2 : 0) + (width >= 2 ? 1 : 0);
      // No clean row: let the widest split of the first line win, so the bad cell is then
      // reported where it is instead of the whole line being one cell.
      if (rows == 0) score = std::max(width, headerCells) >= 2 ? 1 : 0;
    }
    if (score > bestScore) {
      bestScore = score;
      best = d;
    }
  }
  return best;
}

}  // namespace

std::string_view delimiterName(Delimiter d) {
  switch (d) {
    case Delimiter::Auto: return "auto";
    case Delimiter::Comma: return "comma";
    case Delimiter::Tab: return "tab";
    case Delimiter::Semicolon: return "semicolon";
    case Delimiter::Whitespace: return "whitespace";
  }
  return "?";
}

bool parseDelimiter(std::string_view text, Delimiter& out) {
  for (Delimiter d : {Delimiter::Auto, Delimiter::Comma, Delimiter::Tab, Delimiter::Semicolon,
                      Delimiter::Whitespace})
    if (text == delimiterName(d)) {
      out = d;
      return true;
    }
  return false;
}

static std::string formatLocation(const std::string& file, std::uint64_t line, int column,
                                  const std::string& name, const std::string& message) {
  // Appended piece by piece: GCC 12 at -O3 warns (-Wrestrict, a false positive, GCC bug
  // 105329) on "literal" + std::to_string(...) here.
  std::string s = file;
  if (line > 0) s.append(":").append(std::to_string(line));
  s.append(": ");
  if (column > 0) {
    s.append("column ").append(std::to_string(column));
    if (!name.empty()) s.append(" (").append(name).append(")");
    s.append(": ");
  }
  return s.append(message);
}

RecordingError::RecordingError(std::string file, std::uint64_t line, int column,
                               std::string column_name, std::string message)
    : InputError(formatLocation(file, line, column, column_name, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(std::move(message)) {}

std::optional<std::string> parseNumberCell(std::string_view cell, double& out) {
  if (cell.empty()) return std::string("empty cell");
  std::string_view s = cell;
  if (s.front() == '+') {
    s.remove_prefix(1);
    if (s.empty() || s.front() == '-' || s.front() == '+') return quoted(cell) + " is not a number";
  }
  // Fortran writes double precision exponents with D (1.5D-03); std::from_chars wants E.
  char buf[64];
  if (s.find_first_of("dD") != std::string_view::npos && s.size() < sizeof buf) {
    std::copy(s.begin(), s.end(), buf);
    for (std::size_t i = 0; i < s.size(); ++i)
      if (buf[i] == 'd' || buf[i] == 'D') buf[i] = 'e';
    s = std::string_view(buf, s.size());
  }
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (ec == std::errc::result_out_of_range)
    return quoted(cell) + " is out of the range of a double";
  if (ec != std::errc() || ptr != s.data() + s.size()) {
    if (cell.find_first_not_of('*') == std::string_view::npos)
      return quoted(cell) + " is a Fortran field overflow, not a number";
    return quoted(cell) + " is not a number";
  }
  if (!std::isfinite(out)) return quoted(cell) + " is not a finite number";
  return std::nullopt;
}

TextReadResult readDelimitedText(std::istream& in, std::string_view origin, std::uint64_t size_hint,
                                 const TextReadOptions& options, const LayoutSink& on_layout,
                                 const RowSink& on_row, const ReadProgressCallback& progress) {
  const std::string file(origin);
  LineSource source(in, origin, size_hint);
  TextReadResult result;
  TextLayout& layout = result.layout;

  // Gather comments before the data and the first lines, to decide delimiter and header.
  std::vector<SampleLine> sample;
  bool lastTerminated = true;
  std::string_view line;
  bool terminated = false;
  std::uint64_t sampleBytes = 0;
  while (sample.size() < kSampleLines && source.next(line, terminated)) {
    bool comment = false;
    if (isCommentOrBlank(line, comment)) {
      if (comment && sample.empty()) layout.comments.push_back(commentText(line));
      continue;
    }
    sample.push_back({source.lineNumber(), std::string(line)});
    sampleBytes += line.size() + 1;
    lastTerminated = terminated;
  }
  if (sample.empty())
    throw RecordingError(file, 0, 0, "",
                         source.lineNumber() == 0 ? "the file is empty"
                                                  : "holds no data rows (only comments or "
                                                    "blank lines)");

  layout.delimiter = options.delimiter == Delimiter::Auto ? detectDelimiter(sample, options.header)
                                                          : options.delimiter;
  std::vector<std::string_view> cells;
  // The first line fixes the layout (names or width), so it must split even under Skip.
  if (auto p = splitCells(sample.front().text, layout.delimiter, cells))
    throw RecordingError(file, sample.front().number, p->column, "", p->message);
  layout.has_header = options.header == HeaderMode::Present ||
                      (options.header == HeaderMode::Auto && !allNumeric(cells));
  std::size_t first = 0;
  if (layout.has_header) {
    layout.header_line = sample.front().number;
    for (std::string_view c : cells) layout.column_names.push_back(unescapeQuotes(c));
    layout.columns = static_cast<int>(cells.size());
    first = 1;
  } else {
    layout.columns = static_cast<int>(cells.size());
  }
  if (size_hint > 0 && sampleBytes > 0)
    layout.estimated_rows = static_cast<std::uint64_t>(
        static_cast<double>(size_hint) /
        (static_cast<double>(sampleBytes) / static_cast<double>(sample.size())));
  on_layout(layout);

  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(std::max(layout.columns, 1)));
  auto columnName = [&](int column) {
    return column >= 1 && static_cast<std::size_t>(column) <= layout.column_names.size()
               ? layout.column_names[static_cast<std::size_t>(column - 1)]
               : std::string();
  };
  auto reject = [&](std::uint64_t number, bool isLast, RowProblem problem) {
    if (isLast) problem.message += " (the file ends inside this line: truncated?)";
    if (options.bad_lines == BadLinePolicy::Fail)
      throw RecordingError(file, number, problem.column, columnName(problem.column),
                           problem.message);
    if (result.skipped.first.size() < SkipReport::kDetailsKept)
      result.skipped.first.push_back({number, problem.column, problem.message});
    ++result.skipped.count;
  };
  std::uint64_t dataRow = 0;
  auto processRow = [&](std::string_view text, std::uint64_t number, bool isLast) {
    const RowPosition at{number, dataRow++};
    if (auto p = splitCells(text, layout.delimiter, cells)) return reject(number, isLast, *p);
    if (static_cast<int>(cells.size()) != layout.columns) {
      const int count = static_cast<int>(cells.size());
      return reject(number, isLast,
                    {std::min(count, layout.columns) + 1, "row has " + std::to_string(count) +
                                                              " cells, expected " +
                                                              std::to_string(layout.columns)});
    }
    values.clear();
    for (std::size_t i = 0; i < cells.size(); ++i) {
      double v = 0;
      if (auto why = parseNumberCell(cells[i], v))
        return reject(number, isLast, {static_cast<int>(i) + 1, *why});
      values.push_back(v);
    }
    if (auto p = on_row(at, values)) return reject(number, isLast, *p);
    ++result.rows;
  };

  std::uint64_t reported = 0;
  auto report = [&]() {
    reported = source.bytesDone();
    return !progress ||
           progress({source.bytesDone(), std::max(size_hint, source.bytesDone()), result.rows});
  };

  // One line of look-behind, so that only the file's last line can be called truncated: the
  // sample's last line waits as `pending` until we know whether more follows.
  std::string pending;
  bool havePending = false;
  bool pendingTerminated = true;
  std::uint64_t pendingNumber = 0;
  for (std::size_t i = first; i < sample.size(); ++i) {
    if (i + 1 < sample.size()) {
      processRow(sample[i].text, sample[i].number, false);
    } else {
      pending = std::move(sample[i].text);
      pendingNumber = sample[i].number;
      pendingTerminated = lastTerminated;
      havePending = true;
    }
  }
  if (sample.size() == kSampleLines) {
    while (source.next(line, terminated)) {
      bool comment = false;
      if (isCommentOrBlank(line, comment)) continue;
      if (havePending) processRow(pending, pendingNumber, false);
      pending.assign(line);
      havePending = true;
      pendingTerminated = terminated;
      pendingNumber = source.lineNumber();
      if (source.bytesDone() - reported >= kChunk && !report()) {
        result.cancelled = true;
        return result;
      }
    }
  }
  if (havePending) processRow(pending, pendingNumber, !pendingTerminated);
  if (!report()) {
    result.cancelled = true;
    return result;
  }

  if (result.rows == 0) {
    if (result.skipped.count > 0) {
      const SkippedLine& s = result.skipped.first.front();
      throw RecordingError(file, 0, 0, "",
                           "no usable data rows: all " + std::to_string(result.skipped.count) +
                               " were bad (the first, line " + std::to_string(s.line) + ": " +
                               s.message + ")");
    }
    throw RecordingError(file, layout.header_line, 0, "", "has a header but no data rows");
  }
  return result;
}

}  // namespace rrw
