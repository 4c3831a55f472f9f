#include "recordings/recording_align_tools.hpp"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QPushButton>
#include <algorithm>
#include <optional>

#include "model/background_jobs.hpp"
#include "model/history_columns.hpp"
#include "model/recording_store.hpp"
#include "model/run_store.hpp"
#include "rrw/recording_alignment.hpp"

namespace rrw::ui {

RecordingAlignTools::RecordingAlignTools(RunStore& runs, RecordingStore& recordings,
                                         BackgroundJobs& jobs, ComparisonChoice choice,
                                         QWidget* parent)
    : QWidget(parent), runs_(runs), store_(recordings), jobs_(jobs), choice_(std::move(choice)) {
  shiftSpin_ = new QDoubleSpinBox;
  shiftSpin_->setObjectName(QStringLiteral("recordingShift"));
  shiftSpin_->setRange(-1e5, 1e5);
  shiftSpin_->setDecimals(4);
  shiftSpin_->setSingleStep(0.005);
  shiftSpin_->setPrefix(tr("shift "));
  shiftSpin_->setSuffix(tr(" s"));
  shiftSpin_->setAccelerated(true);
  shiftSpin_->setMinimumWidth(110);
  shiftSpin_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  shiftSpin_->setToolTip(
      tr("The recording is drawn at t + shift (arrows or mouse wheel step "
         "5 ms, Ctrl for 50 ms), or Shift + drag it on the time plot"));
  releaseBtn_ = new QPushButton(tr("Release"));
  releaseBtn_->setToolTip(tr("Line the recording's release point up with the run's start"));
  correlateBtn_ = new QPushButton(tr("Correlate"));
  correlateBtn_->setToolTip(tr("The shift of best cross-correlation with the run, this channel"));
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  row->addWidget(shiftSpin_, 1);
  row->addWidget(releaseBtn_);
  row->addWidget(correlateBtn_);

  connect(shiftSpin_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    if (!updatingShift_) setShift(v);
  });
  connect(releaseBtn_, &QPushButton::clicked, this, [this] {
    if (!alignByRelease()) emit statusMessage(tr("No release point found in this recording"), 5000);
  });
  connect(correlateBtn_, &QPushButton::clicked, this,
          &RecordingAlignTools::alignByCrossCorrelation);
}

void RecordingAlignTools::refresh() {
  const RecordingEntry* e = store_.find(choice_.recording());
  for (QWidget* w : std::initializer_list<QWidget*>{shiftSpin_, releaseBtn_, correlateBtn_})
    w->setEnabled(e != nullptr);
  if (!e) return;
  const QSignalBlocker b(shiftSpin_);
  shiftSpin_->setValue(e->shift);
  releaseBtn_->setEnabled(e->release.has_value());
}

void RecordingAlignTools::showShift(double shift) {
  if (shiftSpin_->value() == shift) return;
  updatingShift_ = true;
  shiftSpin_->setValue(shift);
  updatingShift_ = false;
}

double RecordingAlignTools::shift() const {
  const RecordingEntry* e = store_.find(choice_.recording());
  return e ? e->shift : 0.0;
}

void RecordingAlignTools::setShift(double shift) {
  // The store tells the overlay, the fitted curves, the spin box and the residual.
  if (const int id = choice_.recording()) store_.setShift(id, shift);
}

bool RecordingAlignTools::alignByRelease() {
  const RecordingEntry* e = store_.find(choice_.recording());
  if (!e || !e->release) return false;
  const auto sim = runs_.snapshot(choice_.run());
  const double simStart = sim && !sim->empty() ? sim->front().t : 0.0;
  setShift(simStart - *e->release);
  emit statusMessage(tr("Release at %1 s of the recording, shift %2 s")
                         .arg(*e->release, 0, 'f', 3)
                         .arg(shift(), 0, 'f', 4),
                     5000);
  return true;
}

void RecordingAlignTools::alignByCrossCorrelation() {
  const RecordingEntry* e = store_.find(choice_.recording());
  const auto sim = runs_.snapshot(choice_.run());
  const Channel c = choice_.channel();
  if (!e || !sim || sim->size() < 4 || !e->data->has(c)) {
    emit statusMessage(tr("Cross-correlation needs a recording with this channel and a run"), 5000);
    emit shiftEstimated(false);
    return;
  }
  correlateBtn_->setEnabled(false);
  const int id = e->id;
  auto rec = e->data;
  // Shifts up to the longer of the two durations either way: any overlap is considered.
  const double reach = std::max(rec->t.back() - rec->t.front(), sim->back().t - sim->front().t);
  jobs_.run<std::optional<ShiftEstimate>>(
      [rec, sim, c, reach] {
        const std::vector<double> ts = historyTimes(*sim), ys = historyColumn(*sim, stateIndex(c));
        return crossCorrelationShift(rec->t, rec->channel(c), ts, ys, -reach, reach);
      },
      [this, id](std::optional<ShiftEstimate> est) {
        const int selected = choice_.recording();
        correlateBtn_->setEnabled(store_.find(selected) != nullptr);
        if (!est || selected != id) {
          emit statusMessage(tr("No correlation found"), 5000);
          emit shiftEstimated(false);
          return;
        }
        setShift(est->shift);
        emit statusMessage(tr("Cross-correlation %1 at shift %2 s (grid step %3 ms)")
                               .arg(est->correlation, 0, 'f', 3)
                               .arg(est->shift, 0, 'f', 4)
                               .arg(est->step * 1000, 0, 'f', 2),
                           6000);
        emit shiftEstimated(true);
      });
}

}  // namespace rrw::ui
