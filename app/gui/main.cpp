// rollerrig: the Roller Rig Workbench GUI.
#include <QApplication>
#include <QGuiApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QTimer>
#include <QWindow>
#include <cstdio>
#include <optional>

#include "live_rig_window.hpp"
#include "main_window.hpp"
#include "frame_rate_bench.hpp"
#include "startup_run.hpp"
#include "responsiveness_bench.hpp"
#include "view3d/osg_widget.hpp"
#include "view3d/truck_view_dock.hpp"
#include "rrw/parameter_file.hpp"
#include "rrw/presets.hpp"

int main(int argc, char** argv) {
  QElapsedTimer startup;
  startup.start();
  rrw::ui::OsgWidget::prepareProcess();  // before the QApplication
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
  QCommandLineOption shotOpt("screenshot",
                             "Lay out the default window with the root locus computed, save a PNG "
                             "of it and exit.",
                             "FILE");
  QCommandLineOption benchOpt("bench-responsiveness",
                              "Measure event-loop stalls during a long run, print them and exit.");
  QCommandLineOption fpsOpt("measure-fps",
                            "Measure the 3D view's frame rate while the plots update: S seconds "
                            "playing a run, S seconds following a run being computed; print the "
                            "figures and exit (needs OpenGL: under xvfb-run, not offscreen).",
                            "S");
  QCommandLineOption fpsSizeOpt("fps-view-size",
                                "With --measure-fps: float the 3D view and give its drawing area "
                                "this size (default: the docked view of the default layout).",
                                "WxH");
  QCommandLineOption runOpt("run",
                            "Start a run of MODEL (linear or nonlinear) once the window is shown; "
                            "with --screenshot the picture is taken when it has finished.",
                            "MODEL");
  QCommandLineOption speedOpt("speed", "Roller speed of the --run, in ft/s (the thesis's unit).",
                              "FT_PER_S");
  QCommandLineOption durationOpt("duration", "Simulated time of the --run, in s.", "S");
  QCommandLineOption cursorOpt("cursor",
                               "Put the plots' time cursor (and the 3D view) at this time, in s, "
                               "once the --run has finished.",
                               "S");
  QCommandLineOption liveOpt("live", "Open the live rig window (Run > Live Rig) at start.");
  QCommandLineOption demoOpt("live-demo",
                             "Open the live rig full screen with its guided demo running.");
  cli.addOptions({presetOpt, paramsOpt, shotOpt, benchOpt, fpsOpt, fpsSizeOpt, runOpt, speedOpt,
                  durationOpt, cursorOpt, liveOpt, demoOpt});
  // A parameter file given bare, as the desktop entry's "rollerrig %f" does on a double-click.
  cli.addPositionalArgument("file", "Parameter file to open (*.rrp.json).", "[file]");
  cli.process(app);
  const QString paramsPath = cli.isSet(paramsOpt)                   ? cli.value(paramsOpt)
                             : cli.positionalArguments().isEmpty() ? QString()
                                                                    : cli.positionalArguments().first();

  rrw::ui::FrameRateBenchOptions fpsOptions;
  if (cli.isSet(fpsOpt)) {
    bool ok = false;
    fpsOptions.seconds = cli.value(fpsOpt).toDouble(&ok);
    if (!ok || fpsOptions.seconds <= 0 || fpsOptions.seconds > 600) {
      std::fprintf(stderr, "rollerrig: --measure-fps wants seconds between 0 and 600, not '%s'\n",
                   qPrintable(cli.value(fpsOpt)));
      return 2;
    }
    if (QGuiApplication::platformName() == QLatin1String("offscreen")) {
      std::fprintf(stderr, "rollerrig: --measure-fps needs OpenGL (run it under xvfb-run, not "
                           "on the offscreen platform)\n");
      return 2;
    }
  }
  if (cli.isSet(fpsSizeOpt)) {
    const QStringList wh = cli.value(fpsSizeOpt).split(QLatin1Char('x'));
    const int w = wh.size() == 2 ? wh[0].toInt() : 0, h = wh.size() == 2 ? wh[1].toInt() : 0;
    if (w < 160 || h < 120) {
      std::fprintf(stderr, "rollerrig: --fps-view-size wants WxH of at least 160x120, not '%s'\n",
                   qPrintable(cli.value(fpsSizeOpt)));
      return 2;
    }
    fpsOptions.viewSize = QSize(w, h);
  }

  std::optional<rrw::ui::StartupRun> startupRun;
  if (cli.isSet(runOpt)) {
    const auto parsed = rrw::ui::parseStartupRun(cli.value(runOpt), cli.value(speedOpt),
                                                 cli.value(durationOpt), cli.value(cursorOpt));
    if (!parsed.run) {
      std::fprintf(stderr, "rollerrig: %s\n", qPrintable(parsed.error));
      return 2;
    }
    startupRun = parsed.run;
  }

  rrw::ParameterSet set;
  try {
    if (!paramsPath.isEmpty()) {
      set = rrw::loadParameterFile(paramsPath.toStdString());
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

  // Screenshots and the benchmark use the default layout, never the user's saved one.
  rrw::ui::MainWindow::Options options;
  options.restoreSettings = !cli.isSet(shotOpt) && !cli.isSet(benchOpt) && !cli.isSet(fpsOpt);
  rrw::ui::MainWindow window(set, options);
  if (!paramsPath.isEmpty()) window.openFile(paramsPath);
  // The 3D view needs OpenGL, which the offscreen platform (headless widget tests) lacks.
  rrw::ui::TruckView* truckView = nullptr;
  if (QGuiApplication::platformName() != QLatin1String("offscreen"))
    truckView = rrw::ui::attachTruckView(window);
  QAction* liveRig = rrw::ui::attachLiveRig(window);
  window.show();
  if (cli.isSet(liveOpt) || cli.isSet(demoOpt)) {
    liveRig->trigger();
    if (cli.isSet(demoOpt)) {
      rrw::ui::liveRigWindow(window)->showFullScreen();
      rrw::ui::liveRigWindow(window)->panel()->showDemo(true);
    }
  }

  if (cli.isSet(shotOpt)) {
    const QString file = cli.value(shotOpt);
    auto shoot = [&window, file] {
      const bool ok = window.saveScreenshot(file);
      std::fprintf(ok ? stdout : stderr, "%s %s\n", ok ? "wrote" : "could not write",
                   qPrintable(file));
      QApplication::exit(ok ? 0 : 1);
    };
    if (startupRun) {
      QTimer::singleShot(0, &window, [&window, startupRun, shoot] {
        if (!rrw::ui::startStartupRun(window, *startupRun, shoot)) QApplication::exit(1);
      });
    } else {
      QTimer::singleShot(0, &window, shoot);
    }
  } else if (startupRun) {
    QTimer::singleShot(0, &window, [&window, startupRun] {
      rrw::ui::startStartupRun(window, *startupRun, [] {});
    });
  } else if (cli.isSet(fpsOpt)) {
    QTimer::singleShot(0, &window, [&window, truckView, fpsOptions] {
      QApplication::exit(rrw::ui::runFrameRateBench(window, *truckView, fpsOptions));
    });
  } else if (cli.isSet(benchOpt)) {
    while (!window.windowHandle() || !window.windowHandle()->isExposed())
      QApplication::processEvents(QEventLoop::WaitForMoreEvents, 10);
    const qint64 shown = startup.elapsed();
    QTimer::singleShot(0, &window, [&window, shown] {
      QApplication::exit(rrw::ui::runResponsivenessBench(window, shown));
    });
  } else {
    QTimer::singleShot(0, &window, &rrw::ui::MainWindow::offerRecovery);
  }
  return QApplication::exec();
}
