// Recordings drawn over the time-history panels: x in the display length unit, yaw and warp in
// mrad (as the runs), each on the simulation's clock after its time shift. Long recordings are
// drawn as a min/max envelope of time buckets (as TimeHistoryPlot draws long runs), so a
// 10-million-row file costs the plot what a short one does. Plain-Qt interface.
#pragma once

#include <QColor>
#include <QString>
#include <functional>
#include <memory>
#include <vector>

#include "rrw/recording_data.hpp"
#include "rrw/units.hpp"

namespace rrw::ui {

class TimeHistoryPlot;

class RecordingOverlay {
 public:
  static constexpr std::size_t kFullResolutionSamples = 20000;
  static constexpr int kEnvelopeBuckets = 4000;

  RecordingOverlay(TimeHistoryPlot& plot, UnitSystem units);
  ~RecordingOverlay();
  RecordingOverlay(const RecordingOverlay&) = delete;
  RecordingOverlay& operator=(const RecordingOverlay&) = delete;

  // Adds or replaces recording `id`'s traces.
  void set(int id, const QString& label, const QColor& colour,
           std::shared_ptr<const Recording> data, double shift, bool visible);
  void setShift(int id, double shift);
  void setVisible(int id, bool visible);
  void remove(int id);
  void setUnits(UnitSystem units);
  void setLabel(int id, const QString& label);  // the legend's name
  // Shift + left-button drag on a panel slides the recording `target()` names in time;
  // `onShift(id, shift)` receives the new shift (the caller stores it and calls setShift).
  void enableShiftDrag(std::function<int()> target, std::function<void(int, double)> onShift);
  // Points drawn for a recording in a panel (0 when it lacks the channel), for tests.
  int pointCount(int id, int panel) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace rrw::ui
