#include "model/autosave_store.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPointer>
#include <QStandardPaths>
#include <QUuid>
#include <algorithm>

#include "rrw/atomic_file.hpp"
#include "rrw/parameter_file.hpp"

namespace rrw::ui {

namespace {
QString lockPathFor(const QString& autosavePath) {
  return autosavePath.left(autosavePath.size() - 5) + QStringLiteral(".lock");
}
}  // namespace

QString AutosaveStore::defaultDirectory() {
  return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) +
         QStringLiteral("/autosave");
}

AutosaveStore::AutosaveStore(QString directory) : dir_(std::move(directory)) {
  QDir().mkpath(dir_);
  const QString id = QUuid::createUuid().toString(QUuid::WithoutBraces);
  path_ = QDir(dir_).filePath(QStringLiteral("session-%1.json").arg(id));
  lock_ = std::make_unique<QLockFile>(lockPathFor(path_));
  lock_->setStaleLockTime(0);  // only a dead owner makes it stale, never its age
  lock_->tryLock(0);
  writer_.setMaxThreadCount(1);
}

AutosaveStore::~AutosaveStore() { discard(); }

namespace {
std::string autosaveText(const ParameterSet& set, const QString& originPath) {
  QJsonObject wrapper;
  wrapper[QStringLiteral("format")] = QStringLiteral("rollerrig-autosave");
  wrapper[QStringLiteral("origin")] = originPath;
  wrapper[QStringLiteral("saved_at")] = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
  wrapper[QStringLiteral("parameters")] =
      QString::fromStdString(toParameterJson(set, UnitSystem::SI));
  return QJsonDocument(wrapper).toJson().toStdString();
}
}  // namespace

void AutosaveStore::write(const ParameterSet& set, const QString& originPath) {
  flush();
  writeFileAtomically(path_.toStdString(), autosaveText(set, originPath));
}

void AutosaveStore::writeInBackground(const ParameterSet& set, const QString& originPath,
                                      QObject* context,
                                      std::function<void(const QString&)> onError) {
  writer_.start([path = path_.toStdString(), text = autosaveText(set, originPath),
                 ctx = QPointer<QObject>(context), onError = std::move(onError)] {
    try {
      writeFileAtomically(path, text);
    } catch (const InputError& e) {
      const QString message = QString::fromUtf8(e.what());
      if (ctx && onError)
        QMetaObject::invokeMethod(
            ctx, [onError, message] { onError(message); }, Qt::QueuedConnection);
    }
  });
}

void AutosaveStore::flush() { writer_.waitForDone(); }

void AutosaveStore::discard() {
  flush();
  QFile::remove(path_);
}

std::vector<RecoverableSession> AutosaveStore::orphans() const {
  std::vector<RecoverableSession> out;
  const QDir dir(dir_);
  for (const QFileInfo& fi : dir.entryInfoList({QStringLiteral("session-*.json")}, QDir::Files)) {
    const QString file = fi.absoluteFilePath();
    if (file == QFileInfo(path_).absoluteFilePath()) continue;
    QLockFile probe(lockPathFor(file));
    probe.setStaleLockTime(0);
    if (!probe.tryLock(0)) continue;  // its session is alive
    probe.unlock();
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly)) continue;
    const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
    if (o.value(QStringLiteral("format")).toString() != QLatin1String("rollerrig-autosave"))
      continue;
    try {
      const std::string params = o.value(QStringLiteral("parameters")).toString().toStdString();
      out.push_back(
          {file, o.value(QStringLiteral("origin")).toString(),
           QDateTime::fromString(o.value(QStringLiteral("saved_at")).toString(), Qt::ISODate),
           parseParameterJson(params, file.toStdString())});
    } catch (const InputError&) {
      continue;
    }
  }
  std::sort(out.begin(), out.end(),
            [](const auto& a, const auto& b) { return a.savedAt > b.savedAt; });
  return out;
}

void AutosaveStore::removeOrphan(const RecoverableSession& session) {
  QFile::remove(session.autosavePath);
  QFile::remove(lockPathFor(session.autosavePath));
}

}  // namespace rrw::ui
