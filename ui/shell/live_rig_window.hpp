// The live rig as its own window (a classroom projects it full screen), and the hook that puts
// it into the workbench: a "Live Rig" action (F9) in the Run menu.
#pragma once

#include <QWidget>

#include "live/live_rig_panel.hpp"

namespace rrw::ui {

class MainWindow;

class LiveRigWindow : public QWidget {
  Q_OBJECT

 public:
  explicit LiveRigWindow(LiveRigPanel::Options options, QWidget* parent = nullptr);
  LiveRigPanel* panel() const { return panel_; }

 protected:
  void closeEvent(QCloseEvent* event) override;  // stops the rig

 private:
  LiveRigPanel* panel_;
};

// Adds Run > Live Rig (F9) to `window`; the rig window is created on first use, in the
// window's display units. Returns the action.
QAction* attachLiveRig(MainWindow& window);
// The rig window attachLiveRig created, or null before the action was triggered.
LiveRigWindow* liveRigWindow(MainWindow& window);

}  // namespace rrw::ui
