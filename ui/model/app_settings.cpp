#include "model/app_settings.hpp"

#include <QDir>
#include <QSettings>

namespace rrw::ui {

namespace {
constexpr auto kUnits = "display/units";
constexpr auto kRecent = "files/recent";
constexpr auto kGeometry = "window/geometry";
constexpr auto kState = "window/state";
constexpr auto kLastProfile = "recordings/lastProfile";  // recordings_panel.cpp's kProfileKey
}  // namespace

UnitSystem AppSettings::units() {
  UnitSystem u = UnitSystem::Imperial;
  const std::string text = QSettings().value(kUnits, "imperial").toString().toStdString();
  parseUnitSystem(text, u);
  return u;
}

void AppSettings::setUnits(UnitSystem units) {
  const std::string_view name = unitSystemName(units);
  QSettings().setValue(kUnits, QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size())));
}

QStringList AppSettings::recentFiles() { return QSettings().value(kRecent).toStringList(); }

void AppSettings::addRecentFile(const QString& path) {
  const QString clean = QDir::cleanPath(QDir::current().absoluteFilePath(path));
  QStringList list = recentFiles();
  list.removeAll(clean);
  list.prepend(clean);
  while (list.size() > kMaxRecentFiles) list.removeLast();
  QSettings().setValue(kRecent, list);
}

void AppSettings::removeRecentFile(const QString& path) {
  QStringList list = recentFiles();
  list.removeAll(path);
  QSettings().setValue(kRecent, list);
}

QString AppSettings::lastImportProfile() { return QSettings().value(kLastProfile).toString(); }
void AppSettings::setLastImportProfile(const QString& path) {
  QSettings().setValue(kLastProfile, path);
}

QByteArray AppSettings::windowGeometry() { return QSettings().value(kGeometry).toByteArray(); }
QByteArray AppSettings::windowState() { return QSettings().value(kState).toByteArray(); }

void AppSettings::setWindowLayout(const QByteArray& geometry, const QByteArray& state) {
  QSettings s;
  s.setValue(kGeometry, geometry);
  s.setValue(kState, state);
}

}  // namespace rrw::ui
