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
#include <QTabWidget>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <cmath>
#include <fstream>

#include "background_jobs.hpp"
#include "fit_table.hpp"
#include "plot/fit_curves.hpp"
#include "plot/recording_fit_points.hpp"
#include "plot/recording_overlay.hpp"
#include "plot/residual_plot.hpp"
#include "plot/root_locus_plot.hpp"
#include "plot/time_history_plot.hpp"
#include "recording_import_dialog.hpp"
#include "rrw/recording_alignment.hpp"
#include "rrw/recording_csv.hpp"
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
double displayFactor(Channel c, UnitSystem u) { return channelDisplayFactor(c, u); }
QString displayUnit(Channel c, UnitSystem u) { return channelDisplayUnit(c, u); }

constexpr std::size_t kFitCurvePoints = 600;  // smooth at any sample rate
constexpr int kFitTab = 1;  // the tab of the fit's source, window, table and summary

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

RecordingsPanel::RecordingsPanel(RunStore& runs, RecordingStore& recordings,
                                 TimeHistoryPlot& timePlot, RootLocusPlot& locusPlot,
                                 UnitSystem units, QWidget* parent)
    : QWidget(parent),
      runs_(runs),
      store_(recordings),
      timePlot_(timePlot),
      units_(units),
      overlay_(std::make_unique<RecordingOverlay>(timePlot, units)),
      fitCurves_(std::make_unique<FitCurves>(timePlot, units)),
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
  tree_->setMinimumHeight(36);  // the header and a row, in the default layout
  connect(tree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* it) {
    selected_ = it ? it->data(kName, kIdRole).toInt() : 0;
    refreshSelection();
  });
  // Show/hide and rename (double-click, F2) go to the store, which tells every view.
  tree_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  connect(tree_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* it, int col) {
    if (col != kName) return;
    const int id = it->data(kName, kIdRole).toInt();
    store_.setVisible(id, it->checkState(kName) == Qt::Checked);
    store_.setName(id, it->text(kName).trimmed());
    if (const RecordingEntry* e = find(id)) refreshRow(*e);  // an emptied name comes back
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
  fitTable_ = new FitTable;
  fitTable_->setMinimumHeight(30);  // the header and most of a row: the dock is tight

  fitSourceCombo_ = new QComboBox;
  fitSourceCombo_->setObjectName(QStringLiteral("fitSourceCombo"));
  fitSourceCombo_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  fitSourceCombo_->setMinimumContentsLength(8);
  fitSourceCombo_->setToolTip(tr("What to fit: a recording (filled swatch) or a simulated run "
                                 "(open swatch); the channel is the one chosen above"));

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
                         "channel over the window (the source's own clock); Cancel or Escape "
                         "stops a running fit"));
  // Escape stops a running fit wherever the focus is in the window; enabled only then, so it
  // takes nothing from anyone otherwise.
  cancelFitAct_ = new QAction(tr("Cancel Fit"), this);
  cancelFitAct_->setShortcut(QKeySequence(Qt::Key_Escape));
  cancelFitAct_->setShortcutContext(Qt::WindowShortcut);
  cancelFitAct_->setEnabled(false);
  connect(cancelFitAct_, &QAction::triggered, this, &RecordingsPanel::cancelFit);
  addAction(cancelFitAct_);
  auto* fitSourceRow = new QHBoxLayout;
  fitSourceRow->addWidget(new QLabel(tr("Fit:")));
  fitSourceRow->addWidget(fitSourceCombo_, 1);
  auto* fitRow = new QHBoxLayout;
  fitRow->addWidget(fitFrom_, 1);
  fitRow->addWidget(new QLabel(tr("to")));
  fitRow->addWidget(fitTo_, 1);
  fitRow->addWidget(fitBtn_);
  fitLabel_ = new QLabel;
  fitLabel_->setObjectName(QStringLiteral("recordingFitLabel"));
  fitLabel_->setWordWrap(true);
  fitLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  // The residual and the fit (source, window, table, summary) share the dock's one stretchable
  // place as two tabs: the dock has about 290 px of the default layout's right column.
  auto* fitPage = new QWidget;
  auto* fitLayout = new QVBoxLayout(fitPage);
  fitLayout->setContentsMargins(0, 4, 0, 0);
  fitLayout->setSpacing(4);
  fitLayout->addLayout(fitSourceRow);
  fitLayout->addLayout(fitRow);
  fitLayout->addWidget(fitTable_, 1);
  fitLayout->addWidget(fitLabel_);
  tabs_ = new QTabWidget;
  tabs_->setObjectName(QStringLiteral("recordingTabs"));
  tabs_->setDocumentMode(true);
  tabs_->addTab(residual_, tr("Residual"));
  tabs_->addTab(fitPage, tr("Fit"));

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(4);
  layout->addLayout(top);
  layout->addLayout(loadRow);
  layout->addWidget(loadLabel_);
  layout->addWidget(tree_);
  layout->addLayout(runRow);
  layout->addLayout(shiftRow);
  layout->addWidget(tabs_, 1);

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
  connect(fitBtn_, &QPushButton::clicked, this, [this] { fitting() ? cancelFit() : fitSelected(); });
  connect(fitSourceCombo_, &QComboBox::currentIndexChanged, this, [this] {
    setFitSource(fitSource());
  });
  connect(fitTable_, &FitTable::removeRequested, this, [this](int row) {
    if (row >= 0 && row < static_cast<int>(fits_.size()))
      removeFit(fits_[static_cast<std::size_t>(row)].source, fits_[static_cast<std::size_t>(row)].channel);
  });
  // A row of the table picks its source and channel, so its curve and window are the ones shown.
  connect(fitTable_, &QTableWidget::cellClicked, this, [this](int row) {
    if (row < 0 || row >= static_cast<int>(fits_.size())) return;
    const FitRecord r = fits_[static_cast<std::size_t>(row)];
    setChannel(r.channel);
    setFitSource(r.source);
    setFitWindow(r.from, r.to);
  });

  connect(&runs_, &RunStore::runAdded, this, [this] { refillRuns(); });
  connect(&runs_, &RunStore::runRemoved, this, [this](int id) {
    removeFitsOf({FitSource::Run, id});
    refillRuns();
  });
  connect(&runs_, &RunStore::runChanged, this, [this](int id) {
    refillRuns();
    if (id == comparedRun()) updateResidual();
    const RunRecord* r = runs_.find(id);
    if (r) fitCurves_->setVisible(FitSource{FitSource::Run, id}.key(), r->visible);
    updateFitTable();
    updateFitPoints();
  });
  connect(&store_, &RecordingStore::recordingAdded, this, &RecordingsPanel::recordingAdded);
  connect(&store_, &RecordingStore::recordingChanged, this, &RecordingsPanel::recordingChanged);
  connect(&store_, &RecordingStore::recordingRemoved, this, &RecordingsPanel::recordingRemoved);
  connect(&store_, &RecordingStore::shiftChanged, this, [this](int id) {
    const RecordingEntry* e = find(id);
    if (!e) return;
    overlay_->setShift(id, e->shift);
    fitCurves_->setShift(FitSource{FitSource::Recording, id}.key(), e->shift);
    if (id == selected_) {
      if (shiftSpin_->value() != e->shift) {
        updatingShift_ = true;
        shiftSpin_->setValue(e->shift);
        updatingShift_ = false;
      }
      updateResidual();
    }
  });

  overlay_->enableShiftDrag([this] { return selected_; },
                            [this](int id, double s) {
                              if (id == selected_) setShift(s);
                            });
  progress_->hide();
  cancelBtn_->hide();
  refillRuns();
  // Recordings already in the store (the panel may come after them).
  for (const RecordingEntry& e : store_.recordings()) recordingAdded(e.id);
  refreshSelection();
}

RecordingsPanel::~RecordingsPanel() {
  if (cancel_) cancel_->store(true);
  if (fitCancel_) fitCancel_->store(true);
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
    e.name = file;
    e.path = request.path;
    e.data = std::move(outcome.recording);
    e.speed = recordingSpeedFromComments(e.data->comments);
    if (auto c = releaseChannel(*e.data)) e.release = detectReleaseTime(e.data->t, e.data->channel(*c));
    // Simulated runs start at their release (t = 0): line the release up with that.
    e.shift = e.release ? -*e.release : 0.0;
    e.id = store_.add(e);  // the list, the overlay and the run list follow its signal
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

const std::vector<RecordingEntry>& RecordingsPanel::recordings() const { return store_.recordings(); }

const RecordingEntry* RecordingsPanel::find(int id) const { return store_.find(id); }

void RecordingsPanel::recordingAdded(int id) {
  const RecordingEntry* e = find(id);
  if (!e) return;
  overlay_->set(e->id, e->name, e->colour, e->data, e->shift, e->visible);
  addRow(*e);
  refillFitSources();
}

void RecordingsPanel::recordingChanged(int id) {
  const RecordingEntry* e = find(id);
  if (!e) return;
  overlay_->setVisible(id, e->visible);
  overlay_->setLabel(id, e->name);
  fitCurves_->setVisible(FitSource{FitSource::Recording, id}.key(), e->visible);
  refreshRow(*e);
  refillFitSources();
  updateFitTable();
  updateFitPoints();
}

void RecordingsPanel::recordingRemoved(int id) {
  for (int i = 0; i < tree_->topLevelItemCount(); ++i)
    if (tree_->topLevelItem(i)->data(kName, kIdRole).toInt() == id) delete tree_->takeTopLevelItem(i);
  overlay_->remove(id);
  removeFitsOf({FitSource::Recording, id});
  if (selected_ == id) selected_ = 0;
  if (QTreeWidgetItem* it = tree_->currentItem()) selected_ = it->data(kName, kIdRole).toInt();
  refillFitSources();
  refreshSelection();
}

void RecordingsPanel::addRow(const RecordingEntry& e) {
  auto* it = new QTreeWidgetItem;
  it->setData(kName, kIdRole, e.id);
  it->setFlags(it->flags() | Qt::ItemIsUserCheckable | Qt::ItemIsEditable);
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

void RecordingsPanel::removeRecording(int id) { store_.remove(id); }

void RecordingsPanel::setRecordingVisible(int id, bool visible) { store_.setVisible(id, visible); }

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
  for (QWidget* w : std::initializer_list<QWidget*>{shiftSpin_, releaseBtn_, correlateBtn_})
    w->setEnabled(e != nullptr);
  if (e) {
    const QSignalBlocker b(shiftSpin_);
    shiftSpin_->setValue(e->shift);
    releaseBtn_->setEnabled(e->release.has_value());
    // The selected recording is what the next fit is of.
    setFitSource({FitSource::Recording, e->id});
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
  refillFitSources();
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
  // The store tells the overlay, the fitted curves, the spin box and the residual.
  if (selected_) store_.setShift(selected_, shift);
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

QString RecordingsPanel::sourceName(FitSource source) const {
  if (source.kind == FitSource::Run) {
    const RunRecord* r = runs_.find(source.id);
    return r ? r->request.name : QString();
  }
  const RecordingEntry* e = find(source.id);
  return e ? e->name : QString();
}

bool RecordingsPanel::sourceVisible(FitSource source) const {
  if (source.kind == FitSource::Run) {
    const RunRecord* r = runs_.find(source.id);
    return r && r->visible;
  }
  const RecordingEntry* e = find(source.id);
  return e && e->visible;
}

void RecordingsPanel::refillFitSources() {
  const int keep = fitSourceCombo_->currentIndex() < 0 ? 0 : fitSourceCombo_->currentData().toInt();
  const QSignalBlocker b(fitSourceCombo_);
  fitSourceCombo_->clear();
  // Recordings first (filled swatches), then runs (open ones), as in the fit table.
  for (const RecordingEntry& e : store_.recordings())
    fitSourceCombo_->addItem(swatch(e.colour), e.name, FitSource{FitSource::Recording, e.id}.key());
  for (const RunRecord& r : runs_.runs()) {
    QPixmap pm(14, 14);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(r.colour, 2.0));
    p.setBrush(Qt::white);
    p.drawRoundedRect(QRectF(1.5, 1.5, 11, 11), 2, 2);
    p.end();
    fitSourceCombo_->addItem(QIcon(pm), r.request.name, FitSource{FitSource::Run, r.id()}.key());
  }
  const int index = fitSourceCombo_->findData(keep);
  fitSourceCombo_->setCurrentIndex(index >= 0 ? index : (fitSourceCombo_->count() > 0 ? 0 : -1));
  const bool any = fitSourceCombo_->count() > 0;
  fitSourceCombo_->setEnabled(any && !fitting());
  fitFrom_->setEnabled(any && !fitting());
  fitTo_->setEnabled(any && !fitting());
  fitBtn_->setEnabled(any || fitting());
  if (index < 0 && any) setFitSource(fitSource());  // the kept source went: its successor's window
}

FitSource RecordingsPanel::fitSource() const {
  return fitSourceCombo_->currentIndex() < 0 ? FitSource{}
                                             : FitSource::fromKey(fitSourceCombo_->currentData().toInt());
}

void RecordingsPanel::setFitSource(FitSource source) {
  const int index = fitSourceCombo_->findData(source.key());
  if (index < 0) return;
  if (fitSourceCombo_->currentIndex() != index) {
    const QSignalBlocker b(fitSourceCombo_);
    fitSourceCombo_->setCurrentIndex(index);
  }
  // The default window, on the source's own clock: a recording from its release (the free
  // decay) to its end; a run (released at its first sample) all of it.
  if (source.kind == FitSource::Recording) {
    if (const RecordingEntry* e = find(source.id); e && e->data->size() > 0)
      setFitWindow(e->release.value_or(e->data->t.front()), e->data->t.back());
  } else if (const auto sim = runs_.snapshot(source.id); sim && !sim->empty()) {
    setFitWindow(sim->front().t, sim->back().t);
  } else if (const RunRecord* r = runs_.find(source.id)) {
    setFitWindow(0.0, r->request.duration);
  }
  updateFitText();
}

void RecordingsPanel::setFitWindow(double from, double to) {
  fitFrom_->setValue(from);
  fitTo_->setValue(to);
}

std::pair<double, double> RecordingsPanel::fitWindow() const {
  return {fitFrom_->value(), fitTo_->value()};
}

const FitRecord* RecordingsPanel::fitOf(FitSource source, Channel channel) const {
  for (const FitRecord& r : fits_)
    if (r.source == source && r.channel == channel) return &r;
  return nullptr;
}

void RecordingsPanel::setFitRunning(bool running) {
  fitBtn_->setText(running ? tr("Cancel") : tr("Fit"));
  fitBtn_->setEnabled(running || fitSourceCombo_->count() > 0);
  cancelFitAct_->setEnabled(running);
  // The source and window stay as they were asked for while the fit runs.
  fitSourceCombo_->setEnabled(!running && fitSourceCombo_->count() > 0);
  fitFrom_->setEnabled(!running);
  fitTo_->setEnabled(!running);
}

void RecordingsPanel::fitSelected() {
  if (fitting()) return;
  const FitSource source = fitSource();
  const Channel c = channel();
  const QString name = sourceName(source);
  // The samples, as immutable snapshots the worker may read while the lists change.
  std::shared_ptr<const Recording> rec;
  std::shared_ptr<const TimeHistory> sim;
  if (source.kind == FitSource::Recording) {
    if (const RecordingEntry* e = find(source.id); e && e->data->has(c)) rec = e->data;
  } else {
    sim = runs_.snapshot(source.id);
    if (sim && sim->empty()) sim.reset();
  }
  if (!rec && !sim) {
    fitLabel_->setText(source ? tr("%1 has no %2 samples to fit.")
                                    .arg(name.toHtmlEscaped(), QString::fromUtf8(channelName(c).data()))
                              : tr("Import a recording or run a simulation to fit."));
    emit fitFinished(false);
    return;
  }
  auto cancel = std::make_shared<std::atomic<bool>>(false);
  fitCancel_ = cancel;
  setFitRunning(true);
  fitLabel_->setText(tr("Fitting %1, %2... (Cancel or Esc stops)")
                         .arg(name.toHtmlEscaped(), QString::fromUtf8(channelName(c).data())));
  DecayFitOptions options;
  options.from = fitFrom_->value();
  options.to = fitTo_->value();
  options.stop_requested = [cancel] { return cancel->load(std::memory_order_relaxed); };
  struct Outcome {
    std::optional<DecayFit> fit;
    QString error;
    bool cancelled = false;
  };
  jobs_->run<Outcome>(
      [rec, sim, c, options] {
        Outcome o;
        try {
          o.fit = rec ? fitDecayingSinusoid(rec->t, rec->channel(c), options)
                      : fitDecayingSinusoid(*sim, stateIndex(c), options);
        } catch (const FitCancelled&) {
          o.cancelled = true;
        } catch (const InputError& err) {
          o.error = QString::fromUtf8(err.what());
        }
        return o;
      },
      [this, source, c, options, name, rec, sim](Outcome o) {
        fitCancel_.reset();
        setFitRunning(false);
        if (o.cancelled) {
          fitLabel_->setText(tr("Fit of %1 cancelled.").arg(name.toHtmlEscaped()));
          emit statusMessage(tr("Fit of %1 cancelled").arg(name), 4000);
          emit fitCancelled();
          emit fitFinished(false);
          return;
        }
        if (sourceName(source).isNull()) {  // removed while it was fitted
          updateFitText();
          emit fitFinished(false);
          return;
        }
        if (!o.fit) {
          lastError_ = o.error;
          fitLabel_->setText(tr("<span style='color:#b00'>Fit failed: %1</span>").arg(o.error.toHtmlEscaped()));
          emit fitFinished(false);
          return;
        }
        FitRecord record{source, c, *o.fit, options.from, options.to};
        if (auto* old = const_cast<FitRecord*>(fitOf(source, c)))
          *old = record;
        else
          fits_.push_back(record);
        // The fitted curve over the window's samples.
        const double last = rec ? rec->t.back() : sim->back().t;
        const double t0 = o.fit->time_origin, t1 = std::min(options.to, last);
        std::vector<double> ft(kFitCurvePoints), fv(kFitCurvePoints);
        for (std::size_t i = 0; i < ft.size(); ++i) {
          ft[i] = t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(ft.size() - 1);
          fv[i] = (*o.fit)(ft[i]);
        }
        const RecordingEntry* e = source.kind == FitSource::Recording ? find(source.id) : nullptr;
        fitCurves_->set(source.key(), c, std::move(ft), std::move(fv), e ? e->shift : 0.0,
                        sourceVisible(source));
        updateFitTable();
        updateFitText();
        updateFitPoints();
        tabs_->setCurrentIndex(kFitTab);
        for (int row = 0; row < static_cast<int>(fits_.size()); ++row)
          if (fits_[static_cast<std::size_t>(row)].source == source &&
              fits_[static_cast<std::size_t>(row)].channel == c)
            fitTable_->selectRow(row);
        emit fitFinished(true);
      });
}

void RecordingsPanel::cancelFit() {
  if (fitCancel_) fitCancel_->store(true);
}

void RecordingsPanel::removeFit(FitSource source, Channel channel) {
  const auto before = fits_.size();
  std::erase_if(fits_, [&](const FitRecord& r) { return r.source == source && r.channel == channel; });
  if (fits_.size() == before) return;
  fitCurves_->remove(source.key(), channel);
  updateFitTable();
  updateFitText();
  updateFitPoints();
}

void RecordingsPanel::removeFitsOf(FitSource source) {
  std::erase_if(fits_, [&](const FitRecord& r) { return r.source == source; });
  fitCurves_->remove(source.key());
  updateFitTable();
  updateFitText();
  updateFitPoints();
}

QString RecordingsPanel::fitText() const { return fitLabel_->text(); }

void RecordingsPanel::focusFitWindow() {
  tabs_->setCurrentIndex(kFitTab);
  fitFrom_->setFocus(Qt::OtherFocusReason);
  fitFrom_->selectAll();
}

// ---- export ---------------------------------------------------------------------------------

void RecordingsPanel::exportRecording(int id, const QString& path) {
  const RecordingEntry* e = find(id);
  if (!e) {
    emit exportFinished(false, tr("No such recording"));
    return;
  }
  auto rec = e->data;
  std::vector<std::string> comments = rec->comments;  // the SYNTHETIC label and the speed stay
  comments.push_back(QStringLiteral("exported by Roller Rig Workbench from %1 (time shift not applied)")
                         .arg(e->path)
                         .toStdString());
  const UnitSystem units = units_;
  emit statusMessage(tr("Writing %1...").arg(path), 0);
  jobs_->run<QString>(
      [rec, comments, units, path] {
        std::ofstream out(path.toStdString(), std::ios::binary);
        if (!out) return QObject::tr("Could not open %1 for writing").arg(path);
        writeProcessedCsv(out, *rec, units, comments);
        out.close();
        return out ? QString() : QObject::tr("Could not write %1 (disk full?)").arg(path);
      },
      [this, path](QString error) {
        const bool ok = error.isEmpty();
        const QString msg = ok ? tr("Wrote %1").arg(path) : error;
        emit statusMessage(msg, 6000);
        if (!ok) showError(tr("Export recording"), error);
        emit exportFinished(ok, msg);
      });
}

void RecordingsPanel::updateFitText() {
  if (fitting()) return;  // "Fitting..." stays until the fit ends
  const FitSource source = fitSource();
  const Channel c = channel();
  const FitRecord* r = fitOf(source, c);
  if (!r) {
    fitLabel_->setText(source ? tr("No fit of %1, %2 yet: choose the window and press Fit.")
                                    .arg(sourceName(source).toHtmlEscaped(),
                                         QString::fromUtf8(channelName(c).data()))
                              : QString());
    return;
  }
  const DecayFit& f = r->fit;
  // One line in the 300 px dock: the table has the rest, the tooltip the status.
  QString text = tr("95%: <b>ζ</b> %1 ± %2 &nbsp;<b>ω<sub>n</sub></b> %3 ± %4 rad/s")
                     .arg(f.value.zeta, 0, 'f', 4)
                     .arg(kZ95 * f.standard_error.zeta, 0, 'f', 4)
                     .arg(f.value.wn, 0, 'f', 3)
                     .arg(kZ95 * f.standard_error.wn, 0, 'f', 3);
  fitLabel_->setToolTip(tr("%1 of %2, %3: %L4 samples, %5")
                            .arg(source.kind == FitSource::Run ? tr("Run") : tr("Recording"))
                            .arg(sourceName(source), QString::fromUtf8(channelName(c).data()))
                            .arg(f.samples)
                            .arg(QString::fromUtf8(fitStatusName(f.status).data())));
  if (!f.warning.empty())
    text += QStringLiteral("<br><span style='color:#b00'>%1</span>")
                .arg(QString::fromStdString(f.warning).toHtmlEscaped());
  if (source.kind == FitSource::Recording) {
    const RecordingEntry* e = find(source.id);
    if (e && !e->speed)
      text += runs_.find(comparedRun()) ? tr("<br>Plotted at the run's speed (the file names none).")
                                        : tr("<br>Not plotted: the file names no speed and there is no run.");
  }
  fitLabel_->setText(text);
}

void RecordingsPanel::updateFitTable() {
  std::vector<FitTableRow> rows;
  for (const FitRecord& r : fits_) {
    FitTableRow row;
    row.source = sourceName(r.source);
    row.simulated = r.source.kind == FitSource::Run;
    if (row.simulated) {
      const RunRecord* run = runs_.find(r.source.id);
      row.colour = run ? run->colour : QColor(Qt::gray);
      if (run)
        row.note = tr("plotted at the run's %1 %2")
                       .arg(fromSi(run->request.speed, Dimension::Speed, units_), 0, 'f', 2)
                       .arg(unitText(Dimension::Speed, units_));
    } else {
      const RecordingEntry* e = find(r.source.id);
      row.colour = e ? e->colour : QColor(Qt::gray);
    }
    row.channel = r.channel;
    row.fit = r.fit;
    row.from = r.from;
    row.to = r.to;
    rows.push_back(std::move(row));
  }
  fitTable_->setRows(rows, units_);
}

void RecordingsPanel::updateFitPoints() {
  QList<RecordingFitPoint> points;
  const RunRecord* compared = runs_.find(comparedRun());
  for (const FitRecord& r : fits_) {
    // A fit that found no oscillation (its warning) says nothing about the hunting mode.
    if (!r.fit.warning.empty() || !sourceVisible(r.source)) continue;
    std::optional<double> speed;
    if (r.source.kind == FitSource::Run) {
      if (const RunRecord* run = runs_.find(r.source.id)) speed = run->request.speed;
    } else if (const RecordingEntry* e = find(r.source.id)) {
      speed = e->speed ? e->speed
                       : (compared ? std::optional<double>(compared->request.speed) : std::nullopt);
    }
    if (!speed) continue;
    const DecayFit& f = r.fit;
    points << RecordingFitPoint{*speed, f.value.zeta, kZ95 * f.standard_error.zeta, f.value.wn,
                                kZ95 * f.standard_error.wn, r.source.kind == FitSource::Run};
  }
  fitPoints_->setPoints(points, units_);
}

void RecordingsPanel::setUnits(UnitSystem units) {
  if (units == units_) return;
  units_ = units;
  overlay_->setUnits(units);
  fitCurves_->setUnits(units);
  for (const RecordingEntry& e : store_.recordings()) refreshRow(e);
  updateResidual();
  updateFitText();
  updateFitTable();
  updateFitPoints();
}

}  // namespace rrw::ui
