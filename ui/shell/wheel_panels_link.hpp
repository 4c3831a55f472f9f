// Keeps the wheel panels in step with the run list: every run with wheel values gets traces that
// grow as its chunks arrive, follows the run's name and visibility, and goes when the run goes.
// The panels are shown only while such a run exists and the View menu's toggle is on: for linear
// runs they are absent, not drawn empty.
#pragma once

#include <QObject>

class QAction;
class QSplitter;

namespace rrw::ui {

class RunStore;
class WheelHistoryPlot;

class WheelPanelsLink : public QObject {
  Q_OBJECT

 public:
  // `plot` sits in `splitter` (the central plot column); `toggle` is a checkable action.
  WheelPanelsLink(RunStore& store, WheelHistoryPlot* plot, QSplitter* splitter, QAction* toggle,
                  QObject* parent = nullptr);

  // The panels are on screen (a run has wheel values and the toggle is on).
  bool shown() const;

 private:
  void updateShown();

  RunStore& store_;
  WheelHistoryPlot* plot_;
  QSplitter* splitter_;
  QAction* toggle_;
  bool sizedOnce_ = false;
};

}  // namespace rrw::ui
