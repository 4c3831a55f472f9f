// The run list: one row per run (name, parameter set, model, speed, status) in the run's colour,
// and below the runs one row per imported recording (its colour on a wave icon, "recording" in
// the model column, the speed its header names, its sample count), each with a check box to
// show or hide it, rename in place, delete, export and "Fit decaying sinusoid...". The rows
// follow the RunStore and the RecordingStore through their signals and change them through
// their setters; the list owns nothing.
#pragma once

#include <QWidget>

#include "rrw/units.hpp"

class QAction;
class QTreeWidget;
class QTreeWidgetItem;
class QPushButton;

namespace rrw::ui {

class RecordingStore;
class RunStore;

class RunListWidget : public QWidget {
  Q_OBJECT

 public:
  // `recordings` may be null: a list of runs only.
  RunListWidget(RunStore& store, RecordingStore* recordings, UnitSystem units,
                QWidget* parent = nullptr);

  void setUnits(UnitSystem units);
  int selectedRun() const;  // 0 when none (or a recording is selected)
  int selectedRecording() const;  // 0 when none (or a run is selected)
  void selectRun(int id);
  void selectRecording(int id);
  QTreeWidget* tree() const { return tree_; }
  // The row of run `id` / recording `id`, for tests; null when there is none.
  QTreeWidgetItem* runItem(int id) const;
  QTreeWidgetItem* recordingItem(int id) const;
  QAction* fitAction() const { return fit_; }

 signals:
  void selectedRunChanged(int id);
  void selectedRecordingChanged(int id);
  void exportRequested(int id);
  void recordingExportRequested(int id);
  // "Fit decaying sinusoid...": the Recordings dock takes it from there (window, channel).
  void fitRunRequested(int id);
  void fitRecordingRequested(int id);

 private:
  void addRow(int id);
  void updateRow(int id);
  void removeRow(int id);
  void addRecordingRow(int id);
  void updateRecordingRow(int id);
  void removeRecordingRow(int id);
  QTreeWidgetItem* item(int id, bool recording) const;
  void deleteSelected();
  void selectionChanged();

  RunStore& store_;
  RecordingStore* recordings_;
  UnitSystem units_;
  QTreeWidget* tree_;
  QPushButton* export_;
  QPushButton* delete_;
  QAction* fit_ = nullptr;
  bool updating_ = false;
};

}  // namespace rrw::ui
