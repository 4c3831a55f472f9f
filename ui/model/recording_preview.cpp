#include "model/recording_preview.hpp"

#include <QFile>
#include <QFileInfo>
#include <sstream>

namespace rrw::ui {

PreviewSource readPreviewSource(const QString& path, std::size_t maxBytes, int maxLines) {
  PreviewSource s;
  s.path = path;
  QFile f(path);
  if (path.isEmpty()) {
    s.error = QObject::tr("no file chosen");
    return s;
  }
  if (QFileInfo(path).isDir() || !f.open(QIODevice::ReadOnly)) {
    s.error = QObject::tr("%1: cannot open").arg(path);
    return s;
  }
  s.fileBytes = static_cast<std::uint64_t>(f.size());
  const QByteArray head = f.read(static_cast<qint64>(maxBytes));
  s.text.assign(head.constData(), static_cast<std::size_t>(head.size()));
  // Cut after the maxLines-th line end; a partial last line is left out (it is not a truncated
  // file, only where the preview stops).
  std::size_t end = 0;
  int lines = 0;
  for (std::size_t i = 0; i < s.text.size() && lines < maxLines; ++i)
    if (s.text[i] == '\n') {
      ++lines;
      end = i + 1;
    }
  const bool wholeFile = static_cast<std::uint64_t>(s.text.size()) == s.fileBytes;
  if (wholeFile && lines < maxLines) {
    end = s.text.size();  // the whole file: its own last line, complete or not, is the reader's
    if (!s.text.empty() && s.text.back() != '\n') ++lines;
  }
  s.truncated = end < s.fileBytes;
  s.text.resize(end);
  s.lines = lines;
  return s;
}

QString PreviewTable::columnName(int index) const {
  if (index >= 0 && static_cast<std::size_t>(index) < layout.column_names.size() &&
      !layout.column_names[static_cast<std::size_t>(index)].empty())
    return QString::fromStdString(layout.column_names[static_cast<std::size_t>(index)]);
  return QObject::tr("column %1").arg(index + 1);
}

PreviewTable previewTable(const PreviewSource& source, TextReadOptions options, int maxRows) {
  PreviewTable t;
  if (!source.error.isEmpty()) {
    t.error = source.error;
    return t;
  }
  options.bad_lines = BadLinePolicy::Skip;
  // The rows beyond maxRows are cheap to split, but a prefix of the text keeps this a few
  // kilobytes of work whatever the file: the table's rows sit in the first ~1000 lines.
  std::size_t end = 0;
  int lines = 0;
  for (std::size_t i = 0; i < source.text.size() && lines < maxRows + 1000; ++i)
    if (source.text[i] == '\n') {
      ++lines;
      end = i + 1;
    }
  if (lines < maxRows + 1000) end = source.text.size();
  std::istringstream in(source.text.substr(0, end));
  try {
    const TextReadResult r = readDelimitedText(
        in, QFileInfo(source.path).fileName().toStdString(), 0, options,
        [&](const TextLayout& l) { t.layout = l; },
        [&](const RowPosition& at, std::span<const double> cells) -> std::optional<RowProblem> {
          if (t.rows.size() < static_cast<std::size_t>(maxRows)) {
            t.rows.emplace_back(cells.begin(), cells.end());
            t.lines.push_back(at.line);
          }
          return std::nullopt;
        });
    t.layout = r.layout;
    t.skipped = r.skipped.count;
  } catch (const InputError& e) {
    t.error = QString::fromUtf8(e.what());
  }
  return t;
}

PreviewRecording previewRecording(const PreviewSource& source,
                                  const RecordingImportRequest& request) {
  PreviewRecording p;
  if (!source.error.isEmpty()) {
    p.error = source.error;
    return p;
  }
  std::istringstream in(source.text);
  try {
    p.recording = readRequested(in, QFileInfo(source.path).fileName(),
                                static_cast<std::uint64_t>(source.text.size()), request,
                                readOptions(request));
  } catch (const InputError& e) {
    p.error = QString::fromUtf8(e.what());
  }
  return p;
}

}  // namespace rrw::ui
