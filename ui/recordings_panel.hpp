// The Recordings dock: imported recordings (name, channels, duration, speed, colour, show/hide,
// rename, remove), their overlay on the time-history plot, the time shift against a chosen
// simulated run (typed, by the release point, or by cross-correlation), the residual panel with
// its RMS, and the decaying-sinusoid fit of a channel of a recording or of a simulated run: the
// fit table, the fitted curve on the time plot, and zeta and wn on the root-locus speed plots.
//
// The recordings themselves live in the RecordingStore (the run list shows them too); this
// panel owns the fits and follows both stores' signals.
//
// Everything slow runs in BackgroundJobs: the file read (progress, cancel, bounded memory), the
// cross-correlation and the fit (Cancel or Escape stops it at core's next check). The residual
// is computed here, on the GUI thread, because recordingResidual() evaluates at most
// kResidualPoints points.
#pragma once

#include <QColor>
#include <QString>
#include <QWidget>
#include <array>
#include <atomic>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "recording_loader.hpp"
#include "recording_store.hpp"
#include "rrw/decay_fit.hpp"
#include "rrw/recording_data.hpp"
#include "rrw/units.hpp"

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QTreeWidget;
class QTabWidget;
class QTreeWidgetItem;

namespace rrw::ui {

class BackgroundJobs;
class FitCurves;
class FitTable;
class RecordingFitPoints;
class RecordingOverlay;
class ResidualPlot;
class RootLocusPlot;
class RunStore;
class TimeHistoryPlot;

// What a fit is of: a recording (RecordingStore id) or a simulated run (RunStore id).
struct FitSource {
  enum Kind { Recording, Run };
  Kind kind = Recording;
  int id = 0;
  bool operator==(const FitSource&) const = default;
  explicit operator bool() const { return id != 0; }
  // One int for both kinds (recordings > 0, runs < 0): the combo's data and the curves' key.
  int key() const { return kind == Run ? -id : id; }
  static FitSource fromKey(int key) { return key < 0 ? FitSource{Run, -key} : FitSource{Recording, key}; }
};

struct FitRecord {
  FitSource source;
  Channel channel = Channel::X;
  DecayFit fit;
  double from = 0, to = 0;  // the window asked for, s, on the source's own clock
};

class RecordingsPanel : public QWidget {
  Q_OBJECT

 public:
  static constexpr std::size_t kResidualPoints = 20000;

  RecordingsPanel(RunStore& runs, RecordingStore& recordings, TimeHistoryPlot& timePlot,
                  RootLocusPlot& locusPlot, UnitSystem units, QWidget* parent = nullptr);
  ~RecordingsPanel() override;

  QAction* importAction() const { return importAct_; }
  QMenu* recentMenu() const { return recentMenu_; }
  // Recording files dropped anywhere on `window` are imported (parameter files pass through).
  void acceptDropsOn(QWidget* window);
  void setUnits(UnitSystem units);

  // ---- actions (the widgets call these; so do tests) ----------------------------------------
  void showImportDialog(const QString& path = {});
  void startImport(const RecordingImportRequest& request);
  // A file with the settings the dialog would start with (the profile beside it, if any).
  void importFile(const QString& path);
  void cancelImport();
  bool loading() const { return loading_; }
  void removeRecording(int id);
  void setRecordingVisible(int id, bool visible);
  void selectRecording(int id);
  void setComparedRun(int runId);
  void setChannel(Channel c);
  void setShift(double shift);  // of the selected recording
  bool alignByRelease();        // false when no release was detected
  void alignByCrossCorrelation();  // asynchronous: shiftEstimated() follows
  // What the next fit is of; choosing it sets the default window (a recording: its release to
  // its end; a run: all of it). Selecting a recording makes it the fit source.
  void setFitSource(FitSource source);
  // Fits the fit source's chosen channel over the window, asynchronously: fitFinished() follows
  // (fitCancelled() first when cancelled). Ignored while a fit runs.
  void fitSelected();
  void cancelFit();  // the running fit stops at core's next check (within a millisecond or so)
  void setFitWindow(double from, double to);
  void removeFit(FitSource source, Channel channel);
  void focusFitWindow();  // the keyboard to the window's first field
  // Writes the recording as a processed CSV (t, x, yaw, warp in the display units, its header
  // comments kept) on the worker: exportFinished() follows.
  void exportRecording(int id, const QString& path);

  // ---- state, for tests ---------------------------------------------------------------------
  RecordingStore& store() const { return store_; }
  const std::vector<RecordingEntry>& recordings() const;
  const RecordingEntry* find(int id) const;
  int selectedRecording() const { return selected_; }
  int comparedRun() const;
  Channel channel() const;
  double shift() const;
  std::optional<double> residualRms() const { return residualRms_; }  // in SI
  QString fitText() const;
  FitSource fitSource() const;
  std::pair<double, double> fitWindow() const;
  bool fitting() const { return fitCancel_ != nullptr; }
  const std::vector<FitRecord>& fits() const { return fits_; }
  const FitRecord* fitOf(FitSource source, Channel channel) const;
  FitTable* fitTable() const { return fitTable_; }
  FitCurves& fitCurves() const { return *fitCurves_; }
  QPushButton* fitButton() const { return fitBtn_; }
  QString lastError() const { return lastError_; }
  ResidualPlot* residualPlot() const { return residual_; }
  RecordingOverlay& overlay() const { return *overlay_; }
  RecordingFitPoints& fitPoints() const { return *fitPoints_; }
  QTreeWidget* list() const { return tree_; }

 signals:
  void importFinished(bool ok, const QString& message);
  void shiftEstimated(bool ok);
  void fitFinished(bool ok);
  void fitCancelled();
  void exportFinished(bool ok, const QString& message);
  void statusMessage(const QString& text, int timeoutMs);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void startNextImport();
  void finishImport(const RecordingImportRequest& request, LoadOutcome outcome);
  void recordingAdded(int id);
  void recordingChanged(int id);
  void recordingRemoved(int id);
  void addRow(const RecordingEntry& e);
  void refreshRow(const RecordingEntry& e);
  void refillRuns();
  void refillFitSources();
  void refreshSelection();
  void updateResidual();
  void updateFitText();
  void updateFitTable();
  void updateFitPoints();
  void removeFitsOf(FitSource source);
  void setFitRunning(bool running);
  QString sourceName(FitSource source) const;
  bool sourceVisible(FitSource source) const;
  void rebuildRecentMenu();
  void rememberRecent(const QString& path);
  void showError(const QString& title, const QString& message);

  RunStore& runs_;
  RecordingStore& store_;
  TimeHistoryPlot& timePlot_;
  UnitSystem units_;
  std::unique_ptr<RecordingOverlay> overlay_;
  std::unique_ptr<FitCurves> fitCurves_;
  std::unique_ptr<RecordingFitPoints> fitPoints_;
  BackgroundJobs* jobs_ = nullptr;

  std::vector<FitRecord> fits_;
  std::shared_ptr<std::atomic<bool>> fitCancel_;  // set while a fit runs
  int selected_ = 0;
  std::deque<RecordingImportRequest> pending_;
  bool loading_ = false;
  std::shared_ptr<std::atomic<bool>> cancel_;
  std::optional<double> residualRms_;
  QString lastError_;
  QString lastProfile_;
  bool updatingShift_ = false;

  QAction* importAct_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QTreeWidget* tree_ = nullptr;
  QPushButton* removeBtn_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* cancelBtn_ = nullptr;
  QLabel* loadLabel_ = nullptr;
  QComboBox* runCombo_ = nullptr;
  QComboBox* channelCombo_ = nullptr;
  QDoubleSpinBox* shiftSpin_ = nullptr;
  QPushButton* releaseBtn_ = nullptr;
  QPushButton* correlateBtn_ = nullptr;
  ResidualPlot* residual_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  FitTable* fitTable_ = nullptr;
  QComboBox* fitSourceCombo_ = nullptr;
  QAction* cancelFitAct_ = nullptr;
  QDoubleSpinBox* fitFrom_ = nullptr;
  QDoubleSpinBox* fitTo_ = nullptr;
  QPushButton* fitBtn_ = nullptr;
  QLabel* fitLabel_ = nullptr;
};

}  // namespace rrw::ui
