// rollerrig: the Roller Rig Workbench GUI.
#include <QApplication>
#include <QCommandLineParser>
#include <QScreen>
#include <QTimer>
#include <cstdio>

#include "main_window.hpp"
#include "rrw/parameter_file.hpp"
#include "rrw/presets.hpp"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("Roller Rig Workbench");
  QApplication::setOrganizationName("rollerrig");
  QApplication::setApplicationVersion(RRW_VERSION);

  QCommandLineParser cli;
  cli.setApplicationDescription("Lateral dynamics of a 1/5-scale freight truck on a roller rig");
  cli.addHelpOption();
  cli.addVersionOption();
  QCommandLineOption presetOpt("preset", "Built-in parameter set.", "NAME", "vt-1989");
  QCommandLineOption paramsOpt("params", "Parameter file to open.", "FILE");
  QCommandLineOption shotOpt("screenshot", "Lay out the window, save a PNG of it and exit.", "FILE");
  cli.addOptions({presetOpt, paramsOpt, shotOpt});
  cli.process(app);

  rrw::ParameterSet set;
  try {
    if (cli.isSet(paramsOpt)) {
      set = rrw::loadParameterFile(cli.value(paramsOpt).toStdString());
    } else {
      auto found = rrw::findPreset(cli.value(presetOpt).toStdString());
      if (!found) {
        std::fprintf(stderr, "rollerrig: unknown preset '%s'\n", qPrintable(cli.value(presetOpt)));
        return 2;
      }
      set = *found;
    }
  } catch (const rrw::InputError& e) {
    std::fprintf(stderr, "rollerrig: %s\n", e.what());
    return 2;
  }

  rrw::ui::MainWindow window(set);
  window.show();
  if (cli.isSet(shotOpt)) {
    const QString file = cli.value(shotOpt);
    QTimer::singleShot(300, &window, [&window, file] {
      const bool ok = window.grab().save(file);
      std::fprintf(ok ? stdout : stderr, "%s %s\n", ok ? "wrote" : "could not write",
                   qPrintable(file));
      QApplication::exit(ok ? 0 : 1);
    });
  }
  return QApplication::exec();
}
