// The guided demo of the live rig: step by step, on-screen text that says what to watch, and each
// step drives the rig itself (speed, setup, kicks) through the panel's controls, so that a teacher
// can run it end to end with Next and Back. The steps follow thesis 4.3: find the hunting speed by
// raising the speed and nudging the truck; show that it stays centred past that speed until
// kicked; show the warp stiffness's effect; compare with the measured hunting speeds (Table 4).
#pragma once

#include <QObject>
#include <QString>
#include <QWidget>
#include <functional>
#include <optional>
#include <vector>

#include "rrw/live_simulation.hpp"

class QLabel;
class QPushButton;

namespace rrw::ui {

class LiveRigPanel;

class LiveDemo : public QObject {
  Q_OBJECT

 public:
  explicit LiveDemo(LiveRigPanel& panel);

  int stepCount() const;
  int currentStep() const { return step_; }  // -1 before the first
  QString title(int step) const;
  // The step's explanation (rich text), with what the step has found so far.
  QString text(int step) const;
  // The speed at which step 2 saw flange contact first, m/s.
  std::optional<double> foundHuntingSpeed() const { return found_; }
  // The setup and speed the step drives the rig to, and whether it kicks (for tests).
  struct Plan {
    QString setup;
    double speed = 0;  // m/s, final target
    bool recentre = false;
    bool kicks = false;
  };
  Plan plan(int step) const;

 public slots:
  void next();
  void back();
  void goTo(int step);
  void stopDemo();

 signals:
  void textChanged();

 private:
  struct Step {
    QString title;
    Plan plan;
    // Called on each status update while the step is current.
    std::function<void(LiveDemo&, const LiveStatus&)> tick;
  };
  void enter(int step);
  void onStatus(const LiveStatus& s);
  void kickOnce(const LiveStatus& s, double settle);
  QString comparisonTable() const;

  LiveRigPanel& panel_;
  std::vector<Step> steps_;
  int step_ = -1;
  double reachedAt_ = -1;  // simulated time when the speed target was reached
  bool kicked_ = false;
  double nextKickAt_ = 0;  // step 2's schedule
  std::optional<double> found_;
  std::uint64_t entrySeq_ = 0;  // the step's last intent: its ticks wait until it is applied
  std::vector<std::optional<double>> critical_;  // linear critical speed per Table 4 row, m/s
};

// The demo's on-screen pane: step n of N, the title, the text, Back / Next / Close.
class LiveDemoPane : public QWidget {
  Q_OBJECT

 public:
  LiveDemoPane(LiveDemo& demo, QWidget* parent = nullptr);
  QString shownTitle() const;
  QString shownText() const;
  QPushButton* nextButton() const { return next_; }
  QPushButton* backButton() const { return back_; }

 signals:
  void closeRequested();

 private:
  void refresh();
  LiveDemo& demo_;
  QLabel* counter_ = nullptr;
  QLabel* title_ = nullptr;
  QLabel* text_ = nullptr;
  QPushButton* back_ = nullptr;
  QPushButton* next_ = nullptr;
  QPushButton* close_ = nullptr;
};

}  // namespace rrw::ui
