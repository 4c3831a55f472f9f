// --help and --version for the GUI programs, answered before the QApplication exists: a
// QApplication needs a display (and aborts without one), but a user asking for help or a
// script asking for the version may have none.
#pragma once

#include <QCommandLineParser>
#include <QString>
#include <functional>
#include <optional>

namespace rrw::ui {

// When argv asks for --help (-h, -?, --help-all) or --version (-v), prints the help that the
// options `addOptions` puts in a parser give, or rrw::versionText, and returns the exit code (0);
// nothing otherwise. `addOptions` must add the help and version options too (as the program's
// own parser does), so that the help text is the one the program shows with a display.
std::optional<int> answerHelpOrVersion(int& argc, char** argv, const QString& program,
                                       const QString& version,
                                       const std::function<void(QCommandLineParser&)>& addOptions);

}  // namespace rrw::ui
