// The run list: one row per run (name, parameter set, model, speed, status) in the run's colour,
// a check box to show or hide it, rename in place, delete and export.
#pragma once

#include <QWidget>

#include "rrw/units.hpp"

class QTreeWidget;
class QTreeWidgetItem;
class QPushButton;

namespace rrw::ui {

class RunStore;

class RunListWidget : public QWidget {
  Q_OBJECT

 public:
  RunListWidget(RunStore& store, UnitSystem units, QWidget* parent = nullptr);

  void setUnits(UnitSystem units);
  int selectedRun() const;  // 0 when none
  void selectRun(int id);
  QTreeWidget* tree() const { return tree_; }

 signals:
  void selectedRunChanged(int id);
  void exportRequested(int id);

 private:
  void addRow(int id);
  void updateRow(int id);
  void removeRow(int id);
  QTreeWidgetItem* item(int id) const;
  void deleteSelected();

  RunStore& store_;
  UnitSystem units_;
  QTreeWidget* tree_;
  QPushButton* export_;
  QPushButton* delete_;
  bool updating_ = false;
};

}  // namespace rrw::ui
