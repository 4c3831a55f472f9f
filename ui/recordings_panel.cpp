#include "recordings_panel.hpp"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <cmath>

#include "background_jobs.hpp"
#include "plot/recording_fit_points.hpp"
#include "plot/recording_overlay.hpp"
#include "plot/residual_plot.hpp"
#include "plot/root_locus_plot.hpp"
#include "plot/time_history_plot.hpp"
#include "recording_import_dialog.hpp"
#include "rrw/recording_alignment.hpp"
#include "rrw/recording_speed.hpp"
#include "run_store.hpp"
#include "unit_text.hpp"

namespace rrw::ui {

namespace {
enum Column { kName, kChannelsColumn, kDuration, kSpeed };
constexpr int kIdRole = Qt::UserRole + 1;
constexpr int kMaxRecent = 8;
constexpr double kZ95 = 1.959964;  // two-sided 95% quantile of the normal distribution
const QString kRecentKey = QStringLiteral("recordings/recentFiles");
const QString kProfileKey = QStringLiteral("recordings/lastProfile");

// Recordings get dark, saturated colours that no run (Tableau 10), table point or the
// critical-speed red uses, so a measured trace never reads as a simulated one.
QColor recordingColour(int index) {
  static constexpr std::array<QRgb, 4> kColours{0x222222, 0x8e0152, 0x01665e, 0x7f3b08};
  return QColor::fromRgb(kColours[static_cast<std::size_t>(index) % kColours.size()]);
}

QIcon swatch(const QColor& c) {
  QPixmap pm(14, 14);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setPen(c.darker(130));
  p.setBrush(c);
  p.drawRoundedRect(QRectF(1, 1, 12, 12), 2, 2);
  return QIcon(pm);
}

std::vector<double> column(const TimeHistory& h, StateIndex k) {
  std::vector<double> v(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) v[i] = h[i].q[k];
  return v;
}
std::vector<double> times(const TimeHistory& h) {
  std::vector<double> v(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) v[i] = h[i].t;
  return v;
}

// The channels' display units, as the time-history panels show them.
double displayFactor(Channel c, UnitSystem u) {
  return c == Channel::X ? fromSi(1.0, Dimension::Length, u) : 1000.0;
}
QString displayUnit(Channel c, UnitSystem u) {
  return c == Channel::X ? unitText(Dimension::Length, u) : QStringLiteral("mrad");
}

// The channel the release is looked for in: x when the file has it (the largest motion after a
// lateral displacement), else the first it has.
std::optional<Channel> releaseChannel(const Recording& r) {
  for (Channel c : kChannels)
    if (r.has(c)) return c;
  return std::nullopt;
}

bool isRecordingFile(const QString& path) {
  const QString s = QFileInfo(path).fileName().toLower();
  return !s.endsWith(QLatin1String(".json"));
}
}  // namespace

RecordingsPanel::RecordingsPanel(RunStore& runs, TimeHistoryPlot& timePlot,
                                 RootLocusPlot& locusPlot, UnitSystem units, QWidget* parent)
    : QWidget(parent),
      runs_(runs),
      timePlot_(timePlot),
      units_(units),
      overlay_(std::make_unique<RecordingOverlay>(timePlot, units)),
      fitPoints_(std::make_unique<RecordingFitPoints>(locusPlot)),
      jobs_(new BackgroundJobs(this)) {
  setObjectName(QStringLiteral("recordingsPanel"));
  lastProfile_ = QSettings().value(kProfileKey).toString();

  importAct_ = new QAction(tr("&Import Recording..."), this);
  importAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
  connect(importAct_, &QAction::triggered, this, [this] { showImportDialog(); });
  recentMenu_ = new QMenu(tr("Recent Recor&dings"), this);
  rebuildRecentMenu();

  auto* importBtn = new QPushButton(tr("Import..."));
  connect(importBtn, &QPushButton::clicked, this, [this] { showImportDialog(); });
  removeBtn_ = new QPushButton(tr("Remove"));
  connect(removeBtn_, &QPushButton::clicked, this, [this] {
    if (selected_) removeRecording(selected_);
  });
  progress_ = new QProgressBar;
  progress_->setObjectName(QStringLiteral("recordingProgress"));
  progress_->setTextVisible(true);
  cancelBtn_ = new QPushButton(tr("Cancel"));
  connect(cancelBtn_, &QPushButton::clicked, this, &RecordingsPanel::cancelImport);
  auto* top = new QHBoxLayout;
  top->addWidget(importBtn);
  top->addWidget(removeBtn_);
  top->addStretch();
  auto* loadRow = new QHBoxLayout;  // shown while a file loads
  loadRow->addWidget(progress_, 1);
  loadRow->addWidget(cancelBtn_);
  loadLabel_ = new QLabel;
  loadLabel_->setWordWrap(true);
  loadLabel_->setObjectName(QStringLiteral("recordingLoadLabel"));
  loadLabel_->hide();

  tree_ = new QTreeWidget;
  tree_->setObjectName(QStringLiteral("recordingList"));
  tree_->setRootIsDecorated(false);
  tree_->setUniformRowHeights(true);
  tree_->setHeaderLabels({tr("Recording"), tr("Channels"), tr("Duration"), tr("Speed")});
  tree_->header()->setStretchLastSection(false);
  tree_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  tree_->header()->setSectionResizeMode(kName, QHeaderView::Stretch);
  tree_->setTextElideMode(Qt::ElideMiddle);
  tree_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  tree_->setMaximumHeight(80);
  tree_->setMinimumHeight(50);
  connect(tree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* it) {
    selected_ = it ? it->data(kName, kIdRole).toInt() : 0;
    refreshSelection();
  });
  connect(tree_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* it, int col) {
    if (col != kName) return;
    const int id = it->data(kName, kIdRole).toInt();
    const RecordingEntry* e = find(id);
    const bool on = it->checkState(kName) == Qt::Checked;
    if (e && e->visible != on) setRecordingVisible(id, on);
  });

  runCombo_ = new QComboBox;
  runCombo_->setObjectName(QStringLiteral("recordingRunCombo"));
  runCombo_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  runCombo_->setMinimumContentsLength(8);
  channelCombo_ = new QComboBox;
  channelCombo_->addItem(tr("x"), static_cast<int>(Channel::X));
  channelCombo_->addItem(tr("yaw"), static_cast<int>(Channel::Yaw));
  channelCombo_->addItem(tr("warp"), static_cast<int>(Channel::Warp));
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
  shiftSpin_->setToolTip(tr("The recording is drawn at t + shift (arrows or mouse wheel step "
                            "5 ms, Ctrl for 50 ms), or Shift + drag it on the time plot"));
  releaseBtn_ = new QPushButton(tr("Release"));
  releaseBtn_->setToolTip(tr("Line the recording's release point up with the run's start"));
  correlateBtn_ = new QPushButton(tr("Correlate"));
  correlateBtn_->setToolTip(tr("The shift of best cross-correlation with the run, this channel"));
  // Two compact rows: the dock shares the right column (about 300 x 320 px) with the run
  // panel, and the residual plot gets what is left.
  auto* runRow = new QHBoxLayout;
  runRow->addWidget(new QLabel(tr("Run:")));
  runRow->addWidget(runCombo_, 3);
  runRow->addWidget(channelCombo_, 2);
  auto* shiftRow = new QHBoxLayout;
  shiftRow->addWidget(shiftSpin_, 1);
  shiftRow->addWidget(releaseBtn_);
  shiftRow->addWidget(correlateBtn_);

  residual_ = new ResidualPlot;
  residual_->setMinimumHeight(90);

  fitFrom_ = new QDoubleSpinBox;
  fitTo_ = new QDoubleSpinBox;
  for (QDoubleSpinBox* s : {fitFrom_, fitTo_}) {
    s->setRange(-1e6, 1e6);
    s->setDecimals(3);
    s->setSingleStep(0.05);
    s->setSuffix(tr(" s"));
    // Typed, without arrows, and allowed narrower than their longest text: the row must fit
    // the dock's 300 px.
    s->setButtonSymbols(QAbstractSpinBox::NoButtons);
    s->setMinimumWidth(58);
    s->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  }
  fitBtn_ = new QPushButton(tr("Fit"));
  fitBtn_->setObjectName(QStringLiteral("recordingFitButton"));
  fitBtn_->setToolTip(tr("Least-squares fit of A exp(-ζ ωₙ t) sin(ωₙ √(1-ζ²) t + φ) + c to this "
                         "channel over the window (the recording's own clock)"));
  auto* fitRow = new QHBoxLayout;
  fitRow->addWidget(new QLabel(tr("Fit")));
  fitRow->addWidget(fitFrom_, 1);
  fitRow->addWidget(new QLabel(tr("to")));
  fitRow->addWidget(fitTo_, 1);
  fitRow->addWidget(fitBtn_);
  fitLabel_ = new QLabel;
  fitLabel_->setObjectName(QStringLiteral("recordingFitLabel"));
  fitLabel_->setWordWrap(true);
  fitLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(4);
  layout->addLayout(top);
  layout->addLayout(loadRow);
  layout->addWidget(loadLabel_);
  layout->addWidget(tree_);
  layout->addLayout(runRow);
  layout->addLayout(shiftRow);
  layout->addWidget(residual_, 1);
  layout->addLayout(fitRow);
  layout->addWidget(fitLabel_);

  connect(runCombo_, &QComboBox::currentIndexChanged, this, [this] {
    updateResidual();
    updateFitText();
    updateFitPoints();  // a file without a speed is plotted at the compared run's
  });
  connect(channelCombo_, &QComboBox::currentIndexChanged, this, [this] {
    updateResidual();
    updateFitText();
  });
  connect(shiftSpin_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    if (!updatingShift_) setShift(v);
  });
  connect(releaseBtn_, &QPushButton::clicked, this, [this] {
    if (!alignByRelease()) emit statusMessage(tr("No release point found in this recording"), 5000);
  });
  connect(correlateBtn_, &QPushButton::clicked, this, &RecordingsPanel::alignByCrossCorrelation);
  connect(fitBtn_, &QPushButton::clicked, this, &RecordingsPanel::fitSelected);

  connect(&runs_, &RunStore::runAdded, this, [this] { refillRuns(); });
  connect(&runs_, &RunStore::runRemoved, this, [this] { refillRuns(); });
  connect(&runs_, &RunStore::runChanged, this, [this](int id) {
    refillRuns();
    if (id == comparedRun()) updateResidual();
  });

  overlay_->enableShiftDrag([this] { return selected_; },
                            [this](int id, double s) {
                              if (id == selected_) setShift(s);
                            });
  progress_->hide();
  cancelBtn_->hide();
  refillRuns();
  refreshSelection();
}

RecordingsPanel::~RecordingsPanel() {
  if (cancel_) cancel_->store(true);
  delete jobs_;  // joins the worker threads before the data they read go
  jobs_ = nullptr;
}

// ---- import -------------------------------------------------------------------------------

void RecordingsPanel::acceptDropsOn(QWidget* window) {
  window->setAcceptDrops(true);
  window->installEventFilter(this);
}

bool RecordingsPanel::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::DragEnter || event->type() == QEvent::Drop) {
    auto* drop = static_cast<QDropEvent*>(event);
    QStringList files;
    for (const QUrl& u : drop->mimeData()->urls())
      if (u.isLocalFile() && isRecordingFile(u.toLocalFile())) files << u.toLocalFile();
    if (files.isEmpty()) return QWidget::eventFilter(watched, event);
    drop->acceptProposedAction();
    if (event->type() == QEvent::Drop)
      for (const QString& f : files) importFile(f);
    return true;
  }
  return QWidget::eventFilter(watched, event);
}

void RecordingsPanel::showImportDialog(const QString& path) {
  RecordingImportDialog dialog(QString(), this);
  dialog.setFallbackProfile(lastProfile_);
  if (!path.isEmpty()) dialog.setPath(path);
  if (dialog.exec() != QDialog::Accepted) return;
  startImport(dialog.request());
}

void RecordingsPanel::importFile(const QString& path) {
  RecordingImportRequest r;
  r.path = path;
  r.profilePath = siblingProfile(path);
  startImport(r);
}

void RecordingsPanel::startImport(const RecordingImportRequest& request) {
  pending_.push_back(request);
  if (!loading_) startNextImport();
}

void RecordingsPanel::startNextImport() {
  if (pending_.empty()) return;
  const RecordingImportRequest request = pending_.front();
  pending_.pop_front();
  loading_ = true;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  progress_->setRange(0, 0);  // busy until the first report says how big the file is
  progress_->setFormat(QFileInfo(request.path).fileName() + QStringLiteral(" %p%"));
  progress_->show();
  cancelBtn_->show();
  importAct_->setEnabled(true);
  emit statusMessage(tr("Reading %1...").arg(request.path), 0);

  auto cancel = cancel_;
  BackgroundJobs* jobs = jobs_;
  QProgressBar* bar = progress_;
  jobs_->run<LoadOutcome>(
      [request, cancel, jobs, bar] {
        return loadRecording(
            request,
            [jobs, bar](const LoadProgress& p) {
              jobs->post([bar, p] {
                if (p.bytesTotal == 0) return;
                bar->setRange(0, 1000);
                bar->setValue(static_cast<int>(1000.0 * static_cast<double>(p.bytesDone) /
                                               static_cast<double>(p.bytesTotal)));
                bar->setFormat(bar->format().section(QLatin1Char(' '), 0, 0) +
                               QObject::tr(" %p% (%L1 rows)").arg(p.rows));
              });
            },
            *cancel);
      },
      [this, request](LoadOutcome outcome) { finishImport(request, std::move(outcome)); });
}

void RecordingsPanel::cancelImport() {
  pending_.clear();
  if (cancel_) cancel_->store(true);
}

void RecordingsPanel::finishImport(const RecordingImportRequest& request, LoadOutcome outcome) {
  loading_ = false;
  cancel_.reset();
  progress_->hide();
  cancelBtn_->hide();
  const QString file = QFileInfo(request.path).fileName();
  if (outcome.cancelled) {
    emit statusMessage(tr("Import of %1 cancelled").arg(file), 5000);
    emit importFinished(false, tr("cancelled"));
  } else if (!outcome.recording) {
    lastError_ = outcome.error;
    emit statusMessage(tr("Import of %1 failed").arg(file), 8000);
    showError(tr("Import recording"), outcome.error);
    emit importFinished(false, outcome.error);
  } else {
    RecordingEntry e;
    e.id = nextId_++;
    e.name = file;
    e.path = request.path;
    e.data = std::move(outcome.recording);
    e.colour = recordingColour(e.id - 1);
    e.speed = recordingSpeedFromComments(e.data->comments);
    if (auto c = releaseChannel(*e.data)) e.release = detectReleaseTime(e.data->t, e.data->channel(*c));
    // Simulated runs start at their release (t = 0): line the release up with that.
    e.shift = e.release ? -*e.release : 0.0;
    overlay_->set(e.id, e.name, e.colour, e.data, e.shift, true);
    entries_.push_back(e);
    addRow(entries_.back());
    if (!request.profilePath.isEmpty()) {
      lastProfile_ = request.profilePath;
      QSettings().setValue(kProfileKey, lastProfile_);
    }
    rememberRecent(request.path);
    QString msg = tr("Imported %1: %L2 samples").arg(file).arg(e.data->size());
    if (e.data->skipped.count > 0) {
      const auto& first = e.data->skipped.first;
      msg += tr(", %L1 bad lines skipped").arg(e.data->skipped.count);
      if (!first.empty())
        msg += tr(" (first: line %1: %2)").arg(first.front().line).arg(QString::fromStdString(first.front().message));
      loadLabel_->setText(msg);
      loadLabel_->show();
    } else {
      loadLabel_->hide();
    }
    emit statusMessage(msg, 6000);
    selectRecording(e.id);
    if (auto* dock = qobject_cast<QDockWidget*>(parentWidget())) dock->raise();
    emit importFinished(true, msg);
  }
  startNextImport();
}

void RecordingsPanel::showError(const QString& title, const QString& message) {
  // Not exec(): the window (and a test driving it) carries on while the message is up.
  auto* box = new QMessageBox(QMessageBox::Critical, title, message, QMessageBox::Ok, window());
  box->setObjectName(QStringLiteral("recordingErrorBox"));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void RecordingsPanel::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList files = QSettings().value(kRecentKey).toStringList();
  for (const QString& f : files)
    recentMenu_->addAction(QFileInfo(f).fileName(), this, [this, f] { showImportDialog(f); })
        ->setToolTip(f);
  recentMenu_->setToolTipsVisible(true);
  recentMenu_->setEnabled(!files.isEmpty());
}

void RecordingsPanel::rememberRecent(const QString& path) {
  QSettings settings;
  QStringList files = settings.value(kRecentKey).toStringList();
  const QString abs = QFileInfo(path).absoluteFilePath();
  files.removeAll(abs);
  files.prepend(abs);
  while (files.size() > kMaxRecent) files.removeLast();
  settings.setValue(kRecentKey, files);
  rebuildRecentMenu();
}

// ---- the list -----------------------------------------------------------------------------

const RecordingEntry* RecordingsPanel::find(int id) const {
  for (const RecordingEntry& e : entries_)
    if (e.id == id) return &e;
  return nullptr;
}

RecordingEntry* RecordingsPanel::findMutable(int id) {
  return const_cast<RecordingEntry*>(find(id));
}

void RecordingsPanel::addRow(const RecordingEntry& e) {
  auto* it = new QTreeWidgetItem;
  it->setData(kName, kIdRole, e.id);
  it->setFlags(it->flags() | Qt::ItemIsUserCheckable);
  tree_->addTopLevelItem(it);
  refreshRow(e);
}

void RecordingsPanel::refreshRow(const RecordingEntry& e) {
  for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* it = tree_->topLevelItem(i);
    if (it->data(kName, kIdRole).toInt() != e.id) continue;
    const QSignalBlocker block(tree_);
    it->setText(kName, e.name);
    it->setIcon(kName, swatch(e.colour));
    it->setToolTip(kName, e.path + (e.data->synthetic() ? tr("\nSYNTHETIC (made by a program)")
                                                        : QString()));
    it->setCheckState(kName, e.visible ? Qt::Checked : Qt::Unchecked);
    QStringList ch;
    for (Channel c : kChannels)
      if (e.data->has(c)) ch << QString::fromUtf8(channelName(c).data());
    it->setText(kChannelsColumn, ch.join(QLatin1Char(' ')));
    const double dur = e.data->size() ? e.data->t.back() - e.data->t.front() : 0.0;
    it->setText(kDuration, tr("%1 s").arg(dur, 0, 'f', 2));
    it->setToolTip(kDuration, tr("%L1 samples").arg(e.data->size()));
    it->setText(kSpeed, e.speed ? QStringLiteral("%1 %2")
                                      .arg(fromSi(*e.speed, Dimension::Speed, units_), 0, 'f', 2)
                                      .arg(unitText(Dimension::Speed, units_))
                                : tr("?"));
    it->setToolTip(kSpeed, e.speed ? tr("from the file's header")
                                   : tr("the header names no speed: the compared run's is used"));
  }
}

void RecordingsPanel::removeRecording(int id) {
  for (int i = 0; i < tree_->topLevelItemCount(); ++i)
    if (tree_->topLevelItem(i)->data(kName, kIdRole).toInt() == id) delete tree_->takeTopLevelItem(i);
  overlay_->remove(id);
  std::erase_if(entries_, [id](const RecordingEntry& e) { return e.id == id; });
  if (selected_ == id) selected_ = 0;
  if (QTreeWidgetItem* it = tree_->currentItem()) selected_ = it->data(kName, kIdRole).toInt();
  refreshSelection();
  updateFitPoints();
}

void RecordingsPanel::setRecordingVisible(int id, bool visible) {
  RecordingEntry* e = findMutable(id);
  if (!e) return;
  e->visible = visible;
  overlay_->setVisible(id, visible);
  refreshRow(*e);
  updateFitPoints();
}

void RecordingsPanel::selectRecording(int id) {
  for (int i = 0; i < tree_->topLevelItemCount(); ++i)
    if (tree_->topLevelItem(i)->data(kName, kIdRole).toInt() == id)
      tree_->setCurrentItem(tree_->topLevelItem(i));
  selected_ = id;
  refreshSelection();
}

void RecordingsPanel::refreshSelection() {
  const RecordingEntry* e = find(selected_);
  removeBtn_->setEnabled(e != nullptr);
  for (QWidget* w : std::initializer_list<QWidget*>{shiftSpin_, releaseBtn_, correlateBtn_, fitBtn_,
                                                    fitFrom_, fitTo_})
    w->setEnabled(e != nullptr);
  if (e) {
    const QSignalBlocker b(shiftSpin_);
    shiftSpin_->setValue(e->shift);
    releaseBtn_->setEnabled(e->release.has_value());
    // The fit window: from the release (the free decay) to the end, on the recording's clock.
    const double t0 = e->data->t.front(), t1 = e->data->t.back();
    setFitWindow(e->release.value_or(t0), t1);
  }
  updateResidual();
  updateFitText();
}

// ---- comparison with a run ------------------------------------------------------------------

void RecordingsPanel::refillRuns() {
  const int keep = comparedRun();
  const QSignalBlocker b(runCombo_);
  runCombo_->clear();
  for (const RunRecord& r : runs_.runs()) runCombo_->addItem(swatch(r.colour), r.request.name, r.id());
  int index = runCombo_->findData(keep);
  if (index < 0) index = runCombo_->count() - 1;  // the newest run
  runCombo_->setCurrentIndex(index);
  if (comparedRun() != keep) updateResidual();
}

int RecordingsPanel::comparedRun() const {
  return runCombo_->currentIndex() < 0 ? 0 : runCombo_->currentData().toInt();
}

void RecordingsPanel::setComparedRun(int runId) {
  const int index = runCombo_->findData(runId);
  if (index >= 0) runCombo_->setCurrentIndex(index);
}

Channel RecordingsPanel::channel() const {
  return static_cast<Channel>(channelCombo_->currentData().toInt());
}

void RecordingsPanel::setChannel(Channel c) {
  channelCombo_->setCurrentIndex(channelCombo_->findData(static_cast<int>(c)));
}

double RecordingsPanel::shift() const {
  const RecordingEntry* e = find(selected_);
  return e ? e->shift : 0.0;
}

void RecordingsPanel::setShift(double shift) {
  RecordingEntry* e = findMutable(selected_);
  if (!e) return;
  e->shift = shift;
  overlay_->setShift(e->id, shift);
  if (shiftSpin_->value() != shift) {
    updatingShift_ = true;
    shiftSpin_->setValue(shift);
    updatingShift_ = false;
  }
  updateResidual();
}

bool RecordingsPanel::alignByRelease() {
  const RecordingEntry* e = find(selected_);
  if (!e || !e->release) return false;
  const auto sim = runs_.snapshot(comparedRun());
  const double simStart = sim && !sim->empty() ? sim->front().t : 0.0;
  setShift(simStart - *e->release);
  emit statusMessage(tr("Release at %1 s of the recording, shift %2 s")
                         .arg(*e->release, 0, 'f', 3)
                         .arg(shift(), 0, 'f', 4),
                     5000);
  return true;
}

void RecordingsPanel::alignByCrossCorrelation() {
  const RecordingEntry* e = find(selected_);
  const auto sim = runs_.snapshot(comparedRun());
  const Channel c = channel();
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
  jobs_->run<std::optional<ShiftEstimate>>(
      [rec, sim, c, reach] {
        const std::vector<double> ts = times(*sim), ys = column(*sim, stateIndex(c));
        return crossCorrelationShift(rec->t, rec->channel(c), ts, ys, -reach, reach);
      },
      [this, id](std::optional<ShiftEstimate> est) {
        correlateBtn_->setEnabled(find(selected_) != nullptr);
        if (!est || selected_ != id) {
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

void RecordingsPanel::updateResidual() {
  residualRms_.reset();
  const RecordingEntry* e = find(selected_);
  const auto sim = runs_.snapshot(comparedRun());
  const Channel c = channel();
  if (!e) return residual_->clear(tr("Select a recording"));
  if (!e->data->has(c)) return residual_->clear(tr("The recording has no %1 channel").arg(QString::fromUtf8(channelName(c).data())));
  if (!sim || sim->empty()) return residual_->clear(tr("Run a simulation to compare with"));
  const Residual r = recordingResidual(e->data->t, e->data->channel(c), e->shift, times(*sim),
                                       column(*sim, stateIndex(c)), kResidualPoints);
  if (r.t.empty()) return residual_->clear(tr("The shifted recording does not overlap the run"));
  residualRms_ = r.rms;
  const double f = displayFactor(c, units_);
  std::vector<double> shown(r.value.size());
  for (std::size_t i = 0; i < shown.size(); ++i) shown[i] = r.value[i] * f;
  const QString unit = displayUnit(c, units_);
  residual_->setResidual(r.t, shown, unit,
                         tr("RMS %1 %2 over %L3 points").arg(r.rms * f, 0, 'g', 4).arg(unit).arg(r.t.size()),
                         e->colour);
}

// ---- the fit --------------------------------------------------------------------------------

void RecordingsPanel::setFitWindow(double from, double to) {
  fitFrom_->setValue(from);
  fitTo_->setValue(to);
}

void RecordingsPanel::fitSelected() {
  const RecordingEntry* e = find(selected_);
  const Channel c = channel();
  if (!e || !e->data->has(c)) {
    emit fitFinished(false);
    return;
  }
  fitBtn_->setEnabled(false);
  fitLabel_->setText(tr("Fitting..."));
  const int id = e->id;
  auto rec = e->data;
  DecayFitOptions options;
  options.from = fitFrom_->value();
  options.to = fitTo_->value();
  struct Outcome {
    std::optional<DecayFit> fit;
    QString error;
  };
  jobs_->run<Outcome>(
      [rec, c, options] {
        Outcome o;
        try {
          o.fit = fitDecayingSinusoid(rec->t, rec->channel(c), options);
        } catch (const InputError& err) {
          o.error = QString::fromUtf8(err.what());
        }
        return o;
      },
      [this, id, c](Outcome o) {
        fitBtn_->setEnabled(find(selected_) != nullptr);
        RecordingEntry* entry = findMutable(id);
        if (!entry) return;
        if (!o.fit) {
          lastError_ = o.error;
          fitLabel_->setText(tr("<span style='color:#b00'>Fit failed: %1</span>").arg(o.error.toHtmlEscaped()));
          emit fitFinished(false);
          return;
        }
        entry->fits[static_cast<std::size_t>(c)] = o.fit;
        // The fitted curve over the window, 600 points: smooth at any sample rate.
        std::vector<double> ft(600), fv(600);
        const double t0 = o.fit->time_origin;
        const double t1 = std::min(fitTo_->value(), entry->data->t.back());
        for (std::size_t i = 0; i < ft.size(); ++i) {
          ft[i] = t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(ft.size() - 1);
          fv[i] = (*o.fit)(ft[i]);
        }
        overlay_->setFitCurve(id, c, ft, fv);
        updateFitText();
        updateFitPoints();
        emit fitFinished(true);
      });
}

QString RecordingsPanel::fitText() const { return fitLabel_->text(); }

void RecordingsPanel::updateFitText() {
  const RecordingEntry* e = find(selected_);
  const Channel c = channel();
  if (!e || !e->fits[static_cast<std::size_t>(c)]) {
    fitLabel_->setText(e ? tr("No fit of this channel yet: choose the window and press Fit.")
                         : QString());
    return;
  }
  const DecayFit& f = *e->fits[static_cast<std::size_t>(c)];
  const double k = displayFactor(c, units_);
  QString text =
      tr("<b>ζ = %1 ± %2</b> &nbsp; <b>ω<sub>n</sub> = %3 ± %4 rad/s</b> (95%)<br>"
         "A = %5 %6, RMS residual %7 %6, %L8 samples, %9")
          .arg(f.value.zeta, 0, 'f', 4)
          .arg(kZ95 * f.standard_error.zeta, 0, 'f', 4)
          .arg(f.value.wn, 0, 'f', 3)
          .arg(kZ95 * f.standard_error.wn, 0, 'f', 3)
          .arg(f.value.amplitude * k, 0, 'g', 3)
          .arg(displayUnit(c, units_))
          .arg(f.rms_residual * k, 0, 'g', 3)
          .arg(f.samples)
          .arg(QString::fromUtf8(fitStatusName(f.status).data()));
  if (!f.warning.empty())
    text += QStringLiteral("<br><span style='color:#b00'>%1</span>")
                .arg(QString::fromStdString(f.warning).toHtmlEscaped());
  if (!e->speed) {
    const RunRecord* r = runs_.find(comparedRun());
    text += r ? tr("<br>Plotted at the run's speed (the file names none).")
              : tr("<br>Not plotted: the file names no speed and there is no run.");
  }
  fitLabel_->setText(text);
}

void RecordingsPanel::updateFitPoints() {
  QList<RecordingFitPoint> points;
  const RunRecord* run = runs_.find(comparedRun());
  for (const RecordingEntry& e : entries_) {
    if (!e.visible) continue;
    const std::optional<double> speed =
        e.speed ? e.speed : (run ? std::optional<double>(run->request.speed) : std::nullopt);
    if (!speed) continue;
    for (const auto& f : e.fits) {
      // A fit that found no oscillation (its warning) says nothing about the hunting mode.
      if (!f || !f->warning.empty()) continue;
      points << RecordingFitPoint{*speed, f->value.zeta, kZ95 * f->standard_error.zeta,
                                  f->value.wn, kZ95 * f->standard_error.wn};
    }
  }
  fitPoints_->setPoints(points, units_);
}

void RecordingsPanel::setUnits(UnitSystem units) {
  if (units == units_) return;
  units_ = units;
  overlay_->setUnits(units);
  for (const RecordingEntry& e : entries_) refreshRow(e);
  updateResidual();
  updateFitText();
  updateFitPoints();
}

}  // namespace rrw::ui
