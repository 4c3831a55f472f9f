// The Recordings dock's shift row: the time shift of the selected recording against the
// compared run, typed (or stepped, or dragged on the time plot through the dock), lined up by
// the recording's release point, or estimated by cross-correlation in BackgroundJobs.
//
// The shift itself lives in the RecordingStore, which tells every view; the row only asks for
// changes and shows the selected recording's value.
#pragma once

#include <QString>
#include <QWidget>

#include "model/recording_comparison.hpp"

class QDoubleSpinBox;
class QPushButton;

namespace rrw::ui {

class BackgroundJobs;
class RecordingStore;
class RunStore;

class RecordingAlignTools : public QWidget {
  Q_OBJECT

 public:
  RecordingAlignTools(RunStore& runs, RecordingStore& recordings, BackgroundJobs& jobs,
                      ComparisonChoice choice, QWidget* parent = nullptr);

  void setShift(double shift);  // of the selected recording
  double shift() const;  // the selected recording's, 0 without one
  bool alignByRelease();  // false when no release was detected
  void alignByCrossCorrelation();  // asynchronous: shiftEstimated() follows

  // The dock calls these: another recording was selected; the store changed its shift.
  void refresh();
  void showShift(double shift);

 signals:
  void shiftEstimated(bool ok);
  void statusMessage(const QString& text, int timeoutMs);

 private:
  RunStore& runs_;
  RecordingStore& store_;
  BackgroundJobs& jobs_;
  ComparisonChoice choice_;
  bool updatingShift_ = false;

  QDoubleSpinBox* shiftSpin_ = nullptr;
  QPushButton* releaseBtn_ = nullptr;
  QPushButton* correlateBtn_ = nullptr;
};

}  // namespace rrw::ui
