#include "truck_view_dock.hpp"

#include "main_window.hpp"
#include "parameter_document.hpp"
#include "run_store.hpp"
#include "truck_view.hpp"
#include "view3d/nonlinear_indicators.hpp"

namespace rrw::ui {
namespace {

double runSpeed(const RunStore& store, int id) {
  const RunRecord* r = store.find(id);
  return r ? r->request.speed : 0.0;
}

// Nonlinear runs colour the wheels in flange contact and draw the wheels' lateral forces, from the
// run's own parameter set and model; linear runs show none (nonlinear_indicators.hpp says why).
WheelIndicatorSource indicatorsFor(const RunStore& store, int id) {
  const RunRecord* r = store.find(id);
  if (!r || r->request.model != ModelKind::Nonlinear) return {};
  return nonlinearIndicatorSource(r->request.parameters.values, r->request.speed,
                                  r->request.nonlinearOptions, r->request.geometry);
}

}  // namespace

TruckView* attachTruckView(MainWindow& window) {
  auto* view = new TruckView;
  view->setParameters(window.document().values());
  window.addViewDock(view, QObject::tr("3D view"), Qt::RightDockWidgetArea);

  QObject::connect(&window.document(), &ParameterDocument::changed, view,
                   [view, &window] { view->setParameters(window.document().values()); });

  // Showing a run: its whole snapshot once, then only the new chunks (appendLive), so a long
  // streaming run is never copied again per chunk.
  QObject::connect(&window, &MainWindow::currentRunChanged, view, [view, &window](int id) {
    // The model is built once per run shown, here; each frame only evaluates it.
    view->setWheelIndicatorSource(indicatorsFor(window.runStore(), id));
    view->setRun(id ? window.runSnapshot(id) : nullptr, runSpeed(window.runStore(), id));
  });
  QObject::connect(&window.runStore(), &RunStore::samplesAppended, view,
                   [view, &window](int id, const TimeHistory& chunk) {
                     if (id != window.currentRun()) return;
                     if (!view->run() || view->run()->empty())
                       view->setRun(window.runSnapshot(id), runSpeed(window.runStore(), id));
                     else
                       view->appendLive(chunk, runSpeed(window.runStore(), id));
                   });

  // The time cursor, both ways: each side emits only on a real change, so no echo loop.
  QObject::connect(view, &TruckView::timeChanged, &window, &MainWindow::setTimeCursor);
  QObject::connect(&window, &MainWindow::timeCursorMoved, view, &TruckView::setTime);
  return view;
}

}  // namespace rrw::ui
