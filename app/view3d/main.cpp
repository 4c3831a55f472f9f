// rollerrig-view3d: the truck on the rollers in 3D, playing a linear run, on its own window.
//
//   rollerrig-view3d                                  play the thesis truck at 19.85 ft/s
//   rollerrig-view3d --speed 41 --duration 10         near the linear critical speed
//   rollerrig-view3d --screenshot view.png --time 0.4 --camera top
//   rollerrig-view3d --measure-fps 10                 frames per second at 1280x800, printed
//   rollerrig-view3d --measure-fps 5 --backend widget --scene empty --swap-interval 0
//                                                     what each part of a frame costs
//   rollerrig-view3d --live                           follow a run as it is "computed"
#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>
#include <functional>
#include <memory>

#include "model/command_line.hpp"
#include "rrw/linear_response.hpp"
#include "rrw/presets.hpp"
#include "rrw/units.hpp"
#include "view3d/frame_recorder.hpp"
#include "view3d/osg_widget.hpp"
#include "view3d/truck_view.hpp"

namespace {

std::optional<rrw::ui::CameraPreset> cameraByName(const QString& n) {
  if (n == "iso") return rrw::ui::CameraPreset::Isometric;
  if (n == "top") return rrw::ui::CameraPreset::Top;
  if (n == "front") return rrw::ui::CameraPreset::Front;
  if (n == "side") return rrw::ui::CameraPreset::Side;
  return std::nullopt;
}

// Records the frames the view puts on screen over `seconds` of wall time, first while playing
// (one frame per playback tick, as a user sees it), then with a new frame requested as soon as one
// is swapped (what the renderer can do), and prints the figures of both.
void measureFrameRate(rrw::ui::TruckView& view, double seconds) {
  rrw::ui::OsgWidget* gl = view.osgWidget();
  struct Phase {
    const char* name;
    bool uncapped;
  };
  static const Phase phases[] = {{"playing (60 Hz playback ticks)", false},
                                 {"uncapped (next frame requested on each swap)", true}};
  auto recorder = std::make_shared<rrw::ui::FrameRecorder>(*gl);
  const QSurfaceFormat f = gl->actualFormat();
  std::printf("3D view %dx%d px (%s), GL %d.%d with %d samples, depth %d\n",
              qRound(gl->width() * gl->devicePixelRatioF()),
              qRound(gl->height() * gl->devicePixelRatioF()), rrw::ui::backendName(gl->backend()),
              f.majorVersion(), f.minorVersion(), std::max(0, f.samples()), f.depthBufferSize());
  auto run = std::make_shared<std::function<void(int)>>();
  *run = [&view, gl, seconds, run, recorder](int phase) {
    if (phase == 2) {
      QApplication::exit(0);
      return;
    }
    view.setLooping(true);
    view.play();
    auto conn = std::make_shared<QMetaObject::Connection>();
    if (phases[phase].uncapped)
      *conn =
          QObject::connect(gl, &rrw::ui::OsgWidget::frameSwapped, gl, [gl] { gl->requestFrame(); });
    recorder->start();
    QTimer::singleShot(static_cast<int>(seconds * 1000), gl, [=, &view] {
      const rrw::ui::FrameFigures figures = recorder->stop();
      QObject::disconnect(*conn);
      std::printf("  %s:\n%s\n", phases[phase].name,
                  qPrintable(rrw::ui::describe(figures, QStringLiteral("    "))));
      std::fflush(stdout);
      view.pause();
      (*run)(phase + 1);
    });
  };
  (*run)(0);
}

}  // namespace

int main(int argc, char** argv) {
  QCommandLineOption presetOpt("preset", "Built-in parameter set.", "NAME", "vt-1989");
  QCommandLineOption speedOpt("speed", "Speed, ft/s.", "FT_S", "19.85");
  QCommandLineOption durationOpt("duration", "Run length, s.", "S", "5");
  QCommandLineOption exaggerationOpt("exaggeration", "Displacement exaggeration.", "K", "10");
  QCommandLineOption cameraOpt("camera", "iso, top, front or side.", "NAME", "iso");
  QCommandLineOption timeOpt("time", "Time to show, s.", "S", "0");
  QCommandLineOption shotOpt("screenshot", "Save the 3D view as PNG and exit.", "FILE");
  QCommandLineOption fpsOpt("measure-fps", "Measure and print frames per second.", "S");
  QCommandLineOption liveOpt("live", "Feed the run in as if it were being computed.");
  QCommandLineOption sizeOpt("size", "Size of the 3D area, WxH pixels.", "WxH", "1280x800");
  QCommandLineOption backendOpt(
      "backend",
      "GL surface: threaded (a native window drawn by a render thread, the default), window "
      "(QOpenGLWindow, drawn on the GUI thread) or widget (QOpenGLWidget).",
      "NAME");
  QCommandLineOption sceneOpt(
      "scene",
      "What to draw, for pricing a frame: full, no-hud (the truck without the "
      "overlay) or empty (only the clear).",
      "WHAT", "full");
  QCommandLineOption swapOpt("swap-interval", "Buffer swap interval (0: do not wait for vsync).",
                             "N");
  QCommandLineOption samplesOpt("samples", "Multisampling samples per pixel (0: none).", "N");
  auto addOptions = [&](QCommandLineParser& parser) {
    parser.setApplicationDescription(
        "The 1/5-scale truck on the roller rig in 3D, playing a linear run.");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOptions({presetOpt, speedOpt, durationOpt, exaggerationOpt, cameraOpt, timeOpt,
                       shotOpt, fpsOpt, liveOpt, sizeOpt, backendOpt, sceneOpt, swapOpt,
                       samplesOpt});
  };
  // Without a display too: the QApplication below would abort without one.
  if (auto answered = rrw::ui::answerHelpOrVersion(argc, argv, QStringLiteral("rollerrig-view3d"),
                                                   QStringLiteral(RRW_VERSION), addOptions))
    return *answered;

  rrw::ui::OsgWidget::prepareProcess();  // before the QApplication
  QApplication app(argc, argv);
  QApplication::setApplicationName("rollerrig-view3d");
  QApplication::setApplicationVersion(RRW_VERSION);
  QCommandLineParser cli;
  addOptions(cli);
  cli.process(app);

  // Read by every GL surface created from here on (none exists yet). The profile stays Qt's
  // default: OSG 3.6 on Debian needs a compatibility context (STACK-NOTES).
  QSurfaceFormat format = QSurfaceFormat::defaultFormat();
  if (cli.isSet(swapOpt)) format.setSwapInterval(cli.value(swapOpt).toInt());
  if (cli.isSet(samplesOpt)) format.setSamples(cli.value(samplesOpt).toInt());
  QSurfaceFormat::setDefaultFormat(format);
  if (cli.isSet(backendOpt)) {
    const QString b = cli.value(backendOpt);
    if (b != "threaded" && b != "window" && b != "widget") {
      std::fprintf(stderr, "rollerrig-view3d: --backend is threaded, window or widget\n");
      return 2;
    }
    qputenv("RRW_VIEW3D_BACKEND", b.toUtf8());
  }
  const QString scene = cli.value(sceneOpt);
  if (scene != "full" && scene != "no-hud" && scene != "empty") {
    std::fprintf(stderr, "rollerrig-view3d: --scene is full, no-hud or empty\n");
    return 2;
  }

  const auto set = rrw::findPreset(cli.value(presetOpt).toStdString());
  if (!set) {
    std::fprintf(stderr, "rollerrig-view3d: unknown preset '%s'\n",
                 qPrintable(cli.value(presetOpt)));
    return 2;
  }
  const auto camera = cameraByName(cli.value(cameraOpt));
  const QStringList size = cli.value(sizeOpt).split('x');
  if (!camera || size.size() != 2) {
    std::fprintf(stderr, "rollerrig-view3d: bad --camera or --size\n");
    return 2;
  }

  rrw::LinearRunSettings settings;
  settings.speed = cli.value(speedOpt).toDouble() * rrw::kMetresPerFoot;
  settings.duration = cli.value(durationOpt).toDouble();
  settings.step = 1e-3;
  settings.initial = rrw::thesisInitialState();
  std::shared_ptr<const rrw::TimeHistory> run;
  try {
    run = std::make_shared<const rrw::TimeHistory>(rrw::linearResponse(set->values, settings));
  } catch (const rrw::InputError& e) {
    std::fprintf(stderr, "rollerrig-view3d: %s\n", e.what());
    return 2;
  }

  rrw::ui::TruckView view;
  view.setWindowTitle("Roller rig: truck on the rollers");
  view.setParameters(set->values);
  view.setExaggeration(cli.value(exaggerationOpt).toDouble());
  view.osgWidget()->setFixedSize(size[0].toInt(), size[1].toInt());
  if (scene != "full") view.setHudVisible(false);
  if (scene == "empty") view.osgWidget()->setSceneData(nullptr);
  view.show();
  view.setCameraPreset(*camera);

  if (cli.isSet(liveOpt)) {
    // One batch of samples per 40 ms of wall time, one simulated second per wall second.
    auto* feed = new QTimer(&view);
    auto next = std::make_shared<std::size_t>(0);
    QObject::connect(feed, &QTimer::timeout, &view, [&view, run, next, feed, settings] {
      const std::size_t n = std::min<std::size_t>(40, run->size() - *next);
      view.appendLive(std::span(run->data() + *next, n), settings.speed);
      *next += n;
      if (*next >= run->size()) feed->stop();
    });
    feed->start(40);
  } else {
    view.setRun(run, settings.speed);
    view.setTime(cli.value(timeOpt).toDouble());
  }

  if (cli.isSet(shotOpt)) {
    const QString file = cli.value(shotOpt);
    QTimer::singleShot(300, &view, [&view, file] {
      const bool ok = view.exportImage(file);
      std::printf("%s %s\n", ok ? "wrote" : "could not write", qPrintable(file));
      QApplication::exit(ok ? 0 : 1);
    });
  } else if (cli.isSet(fpsOpt)) {
    const double seconds = cli.value(fpsOpt).toDouble();
    QTimer::singleShot(300, &view, [&view, seconds] { measureFrameRate(view, seconds); });
  } else if (!cli.isSet(liveOpt)) {
    view.play();
  }
  return QApplication::exec();
}
