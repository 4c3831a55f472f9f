// Where import profiles live for the GUI: the user's own (QStandardPaths AppDataLocation
// /profiles, written with core's atomic saveImportProfile) and the bundled ones
// (resources/recordings/*.profile.json). The last one used is AppSettings::lastImportProfile.
#pragma once

#include <QList>
#include <QString>

#include "rrw/recording_profile.hpp"

namespace rrw::ui {

struct ProfileEntry {
  QString label;  // what the combo shows
  QString path;
  bool bundled = false;
};

// The per-user profiles directory (created on demand by saveProfile, not here).
QString userProfilesDir();
// The user's saved profiles (by name), then the bundled ones; files that do not parse are
// listed too (choosing one shows core's message), since hiding a file would be silent.
QList<ProfileEntry> availableProfiles();
// "<dir>/<name>.profile.json" in the user's directory for a profile named `name` (characters
// a file name cannot carry become '_').
QString userProfilePath(const QString& name);
// Writes `profile` to `path` with core's atomic save, creating the directory; the error text
// (empty on success) names the file.
QString saveProfile(const QString& path, const ImportProfile& profile);

}  // namespace rrw::ui
