#include "model/import_profiles.hpp"

#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include "rrw/resources.hpp"

namespace rrw::ui {

namespace {
const QString kSuffix = QStringLiteral(".profile.json");

QString stemOf(const QFileInfo& f) {
  QString name = f.fileName();
  if (name.endsWith(kSuffix))
    name.chop(kSuffix.size());
  else
    name = f.completeBaseName();
  return name;
}
}  // namespace

QString userProfilesDir() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
      .filePath(QStringLiteral("profiles"));
}

QList<ProfileEntry> availableProfiles() {
  QList<ProfileEntry> out;
  const QDir user(userProfilesDir());
  for (const QFileInfo& f : user.entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
    out.push_back({stemOf(f), f.absoluteFilePath(), false});
  try {
    const QDir bundled(QString::fromStdString((resourceDir() / "recordings").string()));
    for (const QFileInfo& f :
         bundled.entryInfoList({QStringLiteral("*") + kSuffix}, QDir::Files, QDir::Name))
      out.push_back({QObject::tr("%1 (bundled)").arg(stemOf(f)), f.absoluteFilePath(), true});
  } catch (const InputError&) {
    // No resource directory: only the user's profiles.
  }
  return out;
}

QString userProfilePath(const QString& name) {
  QString safe = name.trimmed();
  for (QChar& c : safe)
    if (!(c.isLetterOrNumber() || c == QLatin1Char('-') || c == QLatin1Char('_') ||
          c == QLatin1Char('.')))
      c = QLatin1Char('_');
  if (safe.endsWith(kSuffix)) safe.chop(kSuffix.size());
  if (safe.isEmpty()) safe = QStringLiteral("profile");
  return QDir(userProfilesDir()).filePath(safe + kSuffix);
}

QString saveProfile(const QString& path, const ImportProfile& profile) {
  if (!QDir().mkpath(QFileInfo(path).absolutePath()))
    return QObject::tr("%1: cannot create the directory").arg(QFileInfo(path).absolutePath());
  try {
    saveImportProfile(path.toStdString(), profile);
  } catch (const std::exception& e) {
    return QString::fromUtf8(e.what());
  }
  return {};
}

}  // namespace rrw::ui
