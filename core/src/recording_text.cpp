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

// A number written with a decimal comma ("1,5", "-2,25e-3"), as spreadsheets in much of Europe
// save semicolon-separated files: one comma between digits, no point.
bool hasDecimalComma(std::string_view cell) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t from = i;
    while (i < cell.size() && cell[i] >= '0' && cell[i] <= '9') ++i;
    return i > from;
  };
  if (i < cell.size() && (cell[i] == '+' || cell[i] == '-')) ++i;
  if (!digits() || i >= cell.size() || cell[i] != ',') return false;
  ++i;
  if (!digits()) return false;
  if (i < cell.size() && (cell[i] == 'e' || cell[i] == 'E' || cell[i] == 'd' || cell[i] == 'D')) {
    ++i;
    if (i < cell.size() && (cell[i] == '+' || cell[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == cell.size();
}

std::string decimalCommaMessage(std::string_view cell) {
  std::string fixed(cell);
  std::replace(fixed.begin(), fixed.end(), ',', '.');
  return quoted(cell) + " has a decimal comma: write numbers with a decimal point (" +
         quoted(fixed) + ")";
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

  // The next line without its end ("\n", "\r\n" or a lone "\r", the classic Mac OS end);
  // false at the end of input.
  bool next(std::string_view& line, bool& terminated) {
    for (;;) {
      const std::size_t nl = buf_.find_first_of("\r\n", scan_);
      if (nl != std::string::npos) {
        std::size_t end = nl + 1;
        if (buf_[nl] == '\r') {
          // A '\r' last in the buffer may be the first half of "\r\n": read on to see.
          if (end == buf_.size() && !eof_) {
            scan_ = nl;
            fill();
            continue;
          }
          if (end < buf_.size() && buf_[end] == '\n') ++end;
        }
        line = std::string_view(buf_).substr(pos_, nl - pos_);
        pos_ = end;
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

// How a delimiter separates the cells of a line.
struct CellRules {
  char sep;  // the delimiter, ' ' for whitespace
  bool whitespace;  // any run of blanks separates
  // Padding around a cell: blanks, except a tab when the tab is the delimiter.
  bool isPadding(char c) const { return isBlank(c) && !(c == '\t' && sep == '\t'); }
  bool endsCell(char c) const { return whitespace ? isBlank(c) : c == sep; }
};

CellRules cellRulesOf(Delimiter d) {
  const char sep = d == Delimiter::Comma       ? ','
                   : d == Delimiter::Tab       ? '\t'
                   : d == Delimiter::Semicolon ? ';'
                                               : ' ';
  return {sep, d == Delimiter::Whitespace};
}

// The first index at or after i whose character is not one `skipped` accepts (or the end).
template <class Skipped>
std::size_t skipWhile(std::string_view line, std::size_t i, Skipped skipped) {
  while (i < line.size() && skipped(line[i])) ++i;
  return i;
}

// The index of the quote that closes the one at `open` ("" inside stands for one quote), or
// npos when the line ends first.
std::size_t closingQuote(std::string_view line, std::size_t open) {
  std::size_t j = open + 1;
  while (j < line.size()) {
    if (line[j] == '"') {
      if (j + 1 < line.size() && line[j + 1] == '"') {
        j += 2;
        continue;
      }
      return j;
    }
    ++j;
  }
  return std::string_view::npos;
}

// The quoted cell whose opening quote is at i, without its quotes: i moves past the closing quote
// and the padding after it, which must end the cell.
std::optional<RowProblem> takeQuotedCell(std::string_view line, const CellRules& rules,
                                         std::size_t& i, std::vector<std::string_view>& cells) {
  const int column = static_cast<int>(cells.size()) + 1;
  const std::size_t close = closingQuote(line, i);
  if (close == std::string_view::npos)
    return RowProblem{column, "quote opened but not closed on this line"};
  cells.push_back(line.substr(i + 1, close - i - 1));
  i = skipWhile(line, close + 1, [&](char c) { return rules.isPadding(c); });
  if (i < line.size() && !rules.endsCell(line[i]))
    return RowProblem{column, "text after the closing quote"};
  return std::nullopt;
}

// The unquoted cell starting at i, trimmed: i moves to the character that ends it (or the end).
void takePlainCell(std::string_view line, const CellRules& rules, std::size_t& i,
                   std::vector<std::string_view>& cells) {
  const std::size_t end = skipWhile(line, i, [&](char c) { return !rules.endsCell(c); });
  cells.push_back(trim(line.substr(i, end - i)));
  i = end;
}

// After a cell that ended at i: true when it was the line's last; else i moves past the
// delimiter. A delimiter with nothing but blanks after it ends the line too.
bool isLastCell(std::string_view line, const CellRules& rules, std::size_t& i) {
  if (rules.whitespace) {
    i = skipWhile(line, i, isBlank);
    return i == line.size();
  }
  if (i >= line.size()) return true;
  ++i;  // past the delimiter
  return trim(line.substr(i)).empty();
}

// Splits one line into cells. A cell may be double-quoted (a "" inside stands for one quote and
// the delimiter is literal inside); the view then excludes the quotes but keeps "" doubled.
// A delimiter at the very end of the line does not start a further (empty) cell, since several
// data loggers end every row with one.
std::optional<RowProblem> splitCells(std::string_view line, Delimiter d,
                                     std::vector<std::string_view>& cells) {
  cells.clear();
  const CellRules rules = cellRulesOf(d);
  std::size_t i = 0;
  if (rules.whitespace) {
    i = skipWhile(line, i, isBlank);
    if (i == line.size()) return std::nullopt;
  }
  for (;;) {
    i = skipWhile(line, i, [&](char c) { return rules.isPadding(c); });
    if (i < line.size() && line[i] == '"') {
      if (auto p = takeQuotedCell(line, rules, i, cells)) return p;
    } else {
      takePlainCell(line, rules, i, cells);
    }
    if (isLastCell(line, rules, i)) return std::nullopt;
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

// The comments before the data and the first kSampleLines data lines, from which the layout is
// decided.
struct Sample {
  std::vector<SampleLine> lines;
  bool last_terminated = true;  // the last sampled line ended with '\n'
  std::uint64_t bytes = 0;  // the sampled lines' bytes, newlines included
};

// Reads up to kSampleLines data lines, keeping the '#' comments before the first of them.
Sample readSample(LineSource& source, std::vector<std::string>& comments) {
  Sample sample;
  std::string_view line;
  bool terminated = false;
  while (sample.lines.size() < kSampleLines && source.next(line, terminated)) {
    bool comment = false;
    if (isCommentOrBlank(line, comment)) {
      if (comment && sample.lines.empty()) comments.push_back(commentText(line));
      continue;
    }
    sample.lines.push_back({source.lineNumber(), std::string(line)});
    sample.bytes += line.size() + 1;
    sample.last_terminated = terminated;
  }
  return sample;
}

// Throws unless the sample holds a line that is neither blank nor a comment.
void requireDataLines(const Sample& sample, const LineSource& source, const std::string& file) {
  if (sample.lines.empty())
    throw RecordingError(file, 0, 0, "",
                         source.lineNumber() == 0 ? "the file is empty"
                                                  : "holds no data rows (only comments or "
                                                    "blank lines)");
}

// The first line fixes the header (names or none) and the width, so it must split even under
// Skip.
void takeFirstLine(const SampleLine& first, HeaderMode mode, const std::string& file,
                   TextLayout& layout) {
  std::vector<std::string_view> cells;
  if (auto p = splitCells(first.text, layout.delimiter, cells))
    throw RecordingError(file, first.number, p->column, "", p->message);
  layout.has_header =
      mode == HeaderMode::Present || (mode == HeaderMode::Auto && !allNumeric(cells));
  if (layout.has_header) {
    layout.header_line = first.number;
    for (std::string_view c : cells) layout.column_names.push_back(unescapeQuotes(c));
  }
  layout.columns = static_cast<int>(cells.size());
}

// Rows in the whole input at the sample's mean line length, or 0 without a size hint.
std::uint64_t estimateRows(const Sample& sample, std::uint64_t size_hint) {
  if (size_hint == 0 || sample.bytes == 0) return 0;
  return static_cast<std::uint64_t>(
      static_cast<double>(size_hint) /
      (static_cast<double>(sample.bytes) / static_cast<double>(sample.lines.size())));
}

// The first sampled line (from index `from`) that is a semicolon-separated row of numbers with
// at least one decimal comma, and the column of its first such cell.
struct DecimalCommaRow {
  std::size_t index = 0;
  int column = 0;
  std::string cell;
};
std::optional<DecimalCommaRow> findDecimalCommaRow(const std::vector<SampleLine>& lines,
                                                   std::size_t from) {
  std::vector<std::string_view> cells;
  double v = 0;
  for (std::size_t k = from; k < lines.size(); ++k) {
    if (splitCells(lines[k].text, Delimiter::Semicolon, cells) || cells.size() < 2) continue;
    int column = 0;
    bool numbers = true;
    for (std::size_t c = 0; c < cells.size() && numbers; ++c) {
      if (hasDecimalComma(cells[c])) {
        if (column == 0) column = static_cast<int>(c) + 1;
      } else {
        numbers = !parseNumberCell(cells[c], v);
      }
    }
    if (numbers && column > 0)
      return DecimalCommaRow{k, column, std::string(cells[static_cast<std::size_t>(column - 1)])};
  }
  return std::nullopt;
}

// Delimiter, header, width and row estimate, from the options and the sample. Semicolon files
// with decimal commas are refused here, naming the first such line: split on commas or taken as
// a header they would otherwise end in a baffling complaint about column names or units.
void decideLayout(const Sample& sample, const TextReadOptions& options, std::uint64_t size_hint,
                  const std::string& file, TextLayout& layout) {
  layout.delimiter = options.delimiter == Delimiter::Auto
                         ? detectDelimiter(sample.lines, options.header)
                         : options.delimiter;
  std::optional<DecimalCommaRow> comma;
  if (options.delimiter == Delimiter::Auto || options.delimiter == Delimiter::Semicolon) {
    comma = findDecimalCommaRow(sample.lines, options.header == HeaderMode::Present ? 1 : 0);
    if (comma) layout.delimiter = Delimiter::Semicolon;
  }
  // A first line of numbers is data whatever its commas, so it cannot name the columns.
  if (comma && comma->index == 0)
    throw RecordingError(file, sample.lines.front().number, comma->column, "",
                         decimalCommaMessage(comma->cell));
  takeFirstLine(sample.lines.front(), options.header, file, layout);
  if (comma) {
    const auto c = static_cast<std::size_t>(comma->column - 1);
    throw RecordingError(file, sample.lines[comma->index].number, comma->column,
                         c < layout.column_names.size() ? layout.column_names[c] : std::string(),
                         decimalCommaMessage(comma->cell));
  }
  layout.estimated_rows = estimateRows(sample, size_hint);
}

// Turns data lines into rows for the sink: splits each, checks its width, converts its cells, and
// rejects a bad line by the BadLinePolicy (throws under Fail, counts it in the report under Skip).
class RowProcessor {
 public:
  RowProcessor(const std::string& file, const TextReadOptions& options, const RowSink& on_row,
               TextReadResult& result)
      : file_(file), options_(options), on_row_(on_row), result_(result) {
    values_.reserve(static_cast<std::size_t>(std::max(result_.layout.columns, 1)));
  }

  // `is_last`: the file ends inside this line (no newline after it), which a message mentions.
  void process(std::string_view text, std::uint64_t number, bool is_last) {
    const RowPosition at{number, data_row_++};
    if (auto p = toValues(text)) return reject(number, is_last, std::move(*p));
    if (auto p = on_row_(at, values_)) return reject(number, is_last, std::move(*p));
    ++result_.rows;
  }

 private:
  // The line's cells as numbers in values_, or why they are not a row of the layout.
  std::optional<RowProblem> toValues(std::string_view text) {
    const int columns = result_.layout.columns;
    if (auto p = splitCells(text, result_.layout.delimiter, cells_)) return p;
    if (static_cast<int>(cells_.size()) != columns) {
      const int count = static_cast<int>(cells_.size());
      return RowProblem{
          std::min(count, columns) + 1,
          "row has " + std::to_string(count) + " cells, expected " + std::to_string(columns)};
    }
    values_.clear();
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      double v = 0;
      if (auto why = parseNumberCell(cells_[i], v))
        return RowProblem{static_cast<int>(i) + 1, *why};
      values_.push_back(v);
    }
    return std::nullopt;
  }

  std::string columnName(int column) const {
    const std::vector<std::string>& names = result_.layout.column_names;
    return column >= 1 && static_cast<std::size_t>(column) <= names.size()
               ? names[static_cast<std::size_t>(column - 1)]
               : std::string();
  }

  void reject(std::uint64_t number, bool is_last, RowProblem problem) {
    if (is_last) problem.message += " (the file ends inside this line: truncated?)";
    if (options_.bad_lines == BadLinePolicy::Fail)
      throw RecordingError(file_, number, problem.column, columnName(problem.column),
                           problem.message);
    SkipReport& skipped = result_.skipped;
    if (skipped.first.size() < SkipReport::kDetailsKept)
      skipped.first.push_back({number, problem.column, problem.message});
    ++skipped.count;
  }

  const std::string& file_;
  const TextReadOptions& options_;
  const RowSink& on_row_;
  TextReadResult& result_;
  std::vector<std::string_view> cells_;
  std::vector<double> values_;
  std::uint64_t data_row_ = 0;
};

// One line of look-behind, so that only the file's last line can be called truncated: each data
// line waits here until the next one arrives (or the input ends).
class LookBehind {
 public:
  explicit LookBehind(RowProcessor& rows) : rows_(rows) {}

  // Processes the line waiting, if any, and makes this one wait. `terminated`: it ended with '\n'.
  void push(std::string_view text, std::uint64_t number, bool terminated) {
    if (have_) rows_.process(text_, number_, false);
    text_.assign(text);
    number_ = number;
    terminated_ = terminated;
    have_ = true;
  }
  // The input has ended: processes the line waiting as the last.
  void finish() {
    if (have_) rows_.process(text_, number_, !terminated_);
  }

 private:
  RowProcessor& rows_;
  std::string text_;
  std::uint64_t number_ = 0;
  bool terminated_ = true;
  bool have_ = false;
};

// The sample's data lines (the header left out); only the last one's newline matters.
void pushSample(const Sample& sample, bool has_header, LookBehind& rows) {
  for (std::size_t i = has_header ? 1 : 0; i < sample.lines.size(); ++i) {
    const bool last = i + 1 == sample.lines.size();
    rows.push(sample.lines[i].text, sample.lines[i].number, last ? sample.last_terminated : true);
  }
}

// Progress for the callback, about every kChunk bytes and at the end.
class ProgressReporter {
 public:
  ProgressReporter(const ReadProgressCallback& progress, const LineSource& source,
                   std::uint64_t size_hint, const TextReadResult& result)
      : progress_(progress), source_(source), size_hint_(size_hint), result_(result) {}

  bool due() const { return source_.bytesDone() - reported_ >= kChunk; }
  // False when the callback cancels the read.
  bool report() {
    reported_ = source_.bytesDone();
    return !progress_ || progress_({source_.bytesDone(), std::max(size_hint_, source_.bytesDone()),
                                    result_.rows});
  }

 private:
  const ReadProgressCallback& progress_;
  const LineSource& source_;
  std::uint64_t size_hint_;
  const TextReadResult& result_;
  std::uint64_t reported_ = 0;
};

// The data lines after the sample, to the end of the input, reporting progress on the way. False
// when the callback cancels the read.
bool pushRemainingLines(LineSource& source, LookBehind& rows, ProgressReporter& progress) {
  std::string_view line;
  bool terminated = false;
  while (source.next(line, terminated)) {
    bool comment = false;
    if (isCommentOrBlank(line, comment)) continue;
    rows.push(line, source.lineNumber(), terminated);
    if (progress.due() && !progress.report()) return false;
  }
  return true;
}

// Throws when the sink accepted no row: every row was bad, or there were none after the header.
void requireAcceptedRows(const TextReadResult& result, const std::string& file) {
  if (result.rows > 0) return;
  if (result.skipped.count > 0) {
    const SkippedLine& s = result.skipped.first.front();
    throw RecordingError(file, 0, 0, "",
                         "no usable data rows: all " + std::to_string(result.skipped.count) +
                             " were bad (the first, line " + std::to_string(s.line) + ": " +
                             s.message + ")");
  }
  throw RecordingError(file, result.layout.header_line, 0, "", "has a header but no data rows");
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
    if (hasDecimalComma(cell)) return decimalCommaMessage(cell);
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

  // The first lines decide delimiter and header.
  const Sample sample = readSample(source, result.layout.comments);
  requireDataLines(sample, source, file);
  decideLayout(sample, options, size_hint, file, result.layout);
  on_layout(result.layout);

  RowProcessor processor(file, options, on_row, result);
  LookBehind rows(processor);
  ProgressReporter reporter(progress, source, size_hint, result);
  pushSample(sample, result.layout.has_header, rows);
  // A sample cut short of kSampleLines has read the whole input.
  if (sample.lines.size() == kSampleLines && !pushRemainingLines(source, rows, reporter)) {
    result.cancelled = true;
    return result;
  }
  rows.finish();
  if (!reporter.report()) {
    result.cancelled = true;
    return result;
  }
  requireAcceptedRows(result, file);
  return result;
}

}  // namespace rrw
