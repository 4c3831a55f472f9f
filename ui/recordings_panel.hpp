// The Recordings dock: imported recordings (name, channels, duration, speed, colour, show/hide,
// remove), their overlay on the time-history plot, the time shift against a chosen simulated run
// (typed, by the release point, or by cross-correlation), the residual panel with its RMS, and
// the decaying-sinusoid fit of a channel, whose zeta and wn go on the root-locus speed plots.
//
// Everything slow runs in BackgroundJobs: the file read (progress, cancel, bounded memory), the
// cross-correlation and the fit. The residual is computed here, on the GUI thread, because
// recordingResidual() evaluates at most kResidualPoints points.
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
class QTreeWidgetItem;

namespace rrw::ui {

class BackgroundJobs;
class RecordingFitPoints;
class RecordingOverlay;
class ResidualPlot;
class RootLocusPlot;
class RunStore;
class TimeHistoryPlot;

struct RecordingEntry {
  int id = 0;
  QString name;
  QString path;
  std::shared_ptr<const Recording> data;
  QColor colour;
  bool visible = true;
  double shift = 0;               // s: drawn at t + shift on the simulation's clock
  std::optional<double> release;  // s, on the recording's clock, if detected
  std::optional<double> speed;    // m/s, from the header
  std::array<std::optional<DecayFit>, 3> fits;  // per channel
};

class RecordingsPanel : public QWidget {
  Q_OBJECT

 public:
  static constexpr std::size_t kResidualPoints = 20000;

  RecordingsPanel(RunStore& runs, TimeHistoryPlot& timePlot, RootLocusPlot& locusPlot,
                  UnitSystem units, QWidget* parent = nullptr);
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
  void fitSelected();              // asynchronous: fitFinished() follows
  void setFitWindow(double from, double to);

  // ---- state, for tests ---------------------------------------------------------------------
  const std::vector<RecordingEntry>& recordings() const { return entries_; }
  const RecordingEntry* find(int id) const;
  int selectedRecording() const { return selected_; }
  int comparedRun() const;
  Channel channel() const;
  double shift() const;
  std::optional<double> residualRms() const { return residualRms_; }  // in SI
  QString fitText() const;
  QString lastError() const { return lastError_; }
  ResidualPlot* residualPlot() const { return residual_; }
  RecordingOverlay& overlay() const { return *overlay_; }
  RecordingFitPoints& fitPoints() const { return *fitPoints_; }
  QTreeWidget* list() const { return tree_; }

 signals:
  void importFinished(bool ok, const QString& message);
  void shiftEstimated(bool ok);
  void fitFinished(bool ok);
  void statusMessage(const QString& text, int timeoutMs);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  RecordingEntry* findMutable(int id);
  void startNextImport();
  void finishImport(const RecordingImportRequest& request, LoadOutcome outcome);
  void addRow(const RecordingEntry& e);
  void refreshRow(const RecordingEntry& e);
  void refillRuns();
  void refreshSelection();
  void updateResidual();
  void updateFitText();
  void updateFitPoints();
  void rebuildRecentMenu();
  void rememberRecent(const QString& path);
  void showError(const QString& title, const QString& message);

  RunStore& runs_;
  TimeHistoryPlot& timePlot_;
  UnitSystem units_;
  std::unique_ptr<RecordingOverlay> overlay_;
  std::unique_ptr<RecordingFitPoints> fitPoints_;
  BackgroundJobs* jobs_ = nullptr;

  std::vector<RecordingEntry> entries_;
  int nextId_ = 1;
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
  QDoubleSpinBox* fitFrom_ = nullptr;
  QDoubleSpinBox* fitTo_ = nullptr;
  QPushButton* fitBtn_ = nullptr;
  QLabel* fitLabel_ = nullptr;
};

}  // namespace rrw::ui
