#include "model/command_line.hpp"

#include <QCoreApplication>
#include <cstdio>
#include <cstring>

#include "rrw/about.hpp"

namespace rrw::ui {

std::optional<int> answerHelpOrVersion(int& argc, char** argv, const QString& program,
                                       const QString& version,
                                       const std::function<void(QCommandLineParser&)>& addOptions) {
  bool help = false;
  bool showVersion = false;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    if (std::strcmp(a, "--") == 0) break;
    if (std::strcmp(a, "-h") == 0 || std::strcmp(a, "--help") == 0 || std::strcmp(a, "-?") == 0 ||
        std::strcmp(a, "--help-all") == 0)
      help = true;
    if (std::strcmp(a, "-v") == 0 || std::strcmp(a, "--version") == 0) showVersion = true;
  }
  if (!help && !showVersion) return std::nullopt;
  if (showVersion && !help) {
    const std::string text = rrw::versionText(program.toStdString(), version.toStdString());
    std::fputs(text.c_str(), stdout);
    return 0;
  }
  // The parser's own help, from a core application (no display needed). process() prints it and
  // exits; it reports a bad option beside --help as it would with a display.
  QCoreApplication core(argc, argv);
  QCoreApplication::setApplicationName(program);
  QCoreApplication::setApplicationVersion(version);
  QCommandLineParser parser;
  addOptions(parser);
  parser.process(core);
  parser.showHelp(0);
}

}  // namespace rrw::ui
