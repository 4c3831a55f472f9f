#include "shell/wheel_panels_link.hpp"

#include <QAction>

#include "model/run_store.hpp"
#include "plot/wheel_history_plot.hpp"
#include "shell/plot_split.hpp"

namespace rrw::ui {

WheelPanelsLink::WheelPanelsLink(RunStore& store, WheelHistoryPlot* plot, QSplitter* splitter,
                                 QAction* toggle, QObject* parent)
    : QObject(parent), store_(store), plot_(plot), splitter_(splitter), toggle_(toggle) {
  connect(&store_, &RunStore::runAdded, this, [this](int id) {
    const RunRecord* r = store_.find(id);
    if (!r || !r->hasWheelValues()) return;
    plot_->addRun(id, r->request.name, r->colour, r->request.duration, r->request.step);
    updateShown();
  });
  connect(&store_, &RunStore::wheelSamplesAppended, plot_, &WheelHistoryPlot::appendSamples);
  connect(&store_, &RunStore::runChanged, this, [this](int id) {
    const RunRecord* r = store_.find(id);
    if (!r || !plot_->hasRun(id)) return;
    plot_->setRunVisible(id, r->visible);
    plot_->setRunLabel(id, r->request.name);
    // A run that ended has its envelope's last bucket drawn (a no-op at full resolution).
    if (r->status != RunStatus::Queued && r->status != RunStatus::Running) plot_->finishRun(id);
  });
  connect(&store_, &RunStore::runRemoved, this, [this](int id) {
    plot_->removeRun(id);
    updateShown();
  });
  connect(toggle_, &QAction::toggled, this, &WheelPanelsLink::updateShown);
  updateShown();
}

bool WheelPanelsLink::shown() const { return plot_->runCount() > 0 && toggle_->isChecked(); }

void WheelPanelsLink::updateShown() {
  toggle_->setEnabled(plot_->runCount() > 0);
  const bool show = shown();
  plot_->setVisible(show);
  if (show && !sizedOnce_) {
    // First appearance: the default split with the wheel panels (plot_split.hpp).
    sizedOnce_ = true;
    applyDefaultPlotSplit(*splitter_);
  }
}

}  // namespace rrw::ui
