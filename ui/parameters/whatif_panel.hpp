// Live what-if: sliders with numeric entry for the parameters a rig user turns (yaw and warp
// stiffness, creep factor, conicity, load per wheel, damping) and the speed. A drag is one undo
// step; every move changes the document at once, and the window re-solves the linear model and
// redraws the root locus on the next frame.
#pragma once

#include <QWidget>
#include <vector>

#include "rrw/parameters.hpp"

class QSlider;
class QDoubleSpinBox;
class QLabel;

namespace rrw::ui {

class ParameterDocument;

class WhatIfPanel : public QWidget {
  Q_OBJECT

 public:
  WhatIfPanel(ParameterDocument& doc, UnitSystem units, QWidget* parent = nullptr);

  void setUnits(UnitSystem units);
  double speed() const { return speed_; }  // m/s
  void setSpeed(double speed_si);
  // The slider of a parameter key, or "speed" (tests drive them like a user).
  QSlider* slider(std::string_view key) const;

 signals:
  void speedChanged(double speed_si);

 private:
  struct Row {
    const ParameterInfo* info;  // null for the speed row
    Dimension dimension;
    double lo, hi;  // slider range, SI
    QSlider* slider;
    QDoubleSpinBox* spin;
    QLabel* unit;
  };
  void addRow(const ParameterInfo* info, Dimension dim, double loImp, double hiImp);
  void show(Row& row, double si);
  void refresh(const QString& key);
  void onSlider(Row& row, int position);
  void onSpin(Row& row, double shown);
  void apply(Row& row, double si, int gesture);

  ParameterDocument& doc_;
  UnitSystem units_;
  std::vector<Row> rows_;
  double speed_ = 0;
  int gesture_ = 0;
  int nextGesture_ = 1;
};

}  // namespace rrw::ui
