#include "recording_loader.hpp"

#include <QDir>
#include <QFileInfo>
#include <filesystem>

#include "rrw/recording_profile.hpp"
#include "rrw/recording_readers.hpp"

namespace rrw::ui {

RecordingFileKind resolvedKind(const RecordingImportRequest& r) {
  if (r.kind != RecordingFileKind::Auto) return r.kind;
  if (thesisOutputChannel(std::filesystem::path(r.path.toStdString())))
    return RecordingFileKind::ThesisOutput;
  return r.profilePath.isEmpty() ? RecordingFileKind::Processed : RecordingFileKind::Raw;
}

QString siblingProfile(const QString& path) {
  const QFileInfo f(path);
  const QString p = f.dir().filePath(f.completeBaseName() + QStringLiteral(".profile.json"));
  return QFileInfo::exists(p) ? p : QString();
}

LoadOutcome loadRecording(const RecordingImportRequest& request,
                          const std::function<void(const LoadProgress&)>& progress,
                          const std::atomic<bool>& cancel) {
  LoadOutcome out;
  const std::filesystem::path path(request.path.toStdString());
  const QFileInfo info(request.path);
  if (info.exists() && static_cast<std::uint64_t>(info.size()) > kMaxRecordingBytes) {
    out.error = QStringLiteral("%1: the file is %2 GB; the workbench reads at most %3 GB")
                    .arg(request.path)
                    .arg(static_cast<double>(info.size()) / 1e9, 0, 'f', 1)
                    .arg(static_cast<double>(kMaxRecordingBytes) / 1e9, 0, 'f', 1);
    return out;
  }
  RecordingReadOptions options;
  options.text.bad_lines = request.skipBadLines ? BadLinePolicy::Skip : BadLinePolicy::Fail;
  options.sample_rate = request.sampleRate;
  options.length_unit = request.lengthUnit.toStdString();
  options.angle_unit = request.angleUnit.toStdString();
  bool tooLong = false;
  options.progress = [&](const ReadProgress& p) {
    if (progress) progress({p.bytes_done, p.bytes_total, p.rows});
    if (p.rows > kMaxRecordingRows) {
      tooLong = true;
      return false;
    }
    return !cancel.load();
  };
  try {
    std::optional<Recording> r;
    switch (resolvedKind(request)) {
      case RecordingFileKind::Raw:
        r = readRawRecording(path, loadImportProfile(request.profilePath.toStdString()), options);
        break;
      case RecordingFileKind::ThesisOutput: r = readThesisOutput(path, options); break;
      default: r = readProcessedRecording(path, options); break;
    }
    if (tooLong) {
      out.error = QStringLiteral("%1: more than %2 million rows; the workbench holds at most that")
                      .arg(request.path)
                      .arg(kMaxRecordingRows / 1'000'000);
    } else if (!r) {
      out.cancelled = true;
    } else {
      out.recording = std::make_shared<const Recording>(std::move(*r));
    }
  } catch (const std::bad_alloc&) {
    out.error = QStringLiteral("%1: not enough memory to hold the recording").arg(request.path);
  } catch (const InputError& e) {
    out.error = QString::fromUtf8(e.what());
  }
  return out;
}

}  // namespace rrw::ui
