// The import dialog's preview: x, yaw and warp of a recording's first lines, as core's reader
// computes them with the mapping being edited, on three stacked panels sharing the time axis
// (the time-history panels' units: x in ft or m, angles in mrad). Plain-Qt interface.
#pragma once

#include <QColor>
#include <QList>
#include <QRect>
#include <QString>
#include <QWidget>
#include <memory>

#include "rrw/recording_data.hpp"
#include "rrw/units.hpp"

namespace rrw::ui {

class RecordingPreviewPlot : public QWidget {
  Q_OBJECT

 public:
  explicit RecordingPreviewPlot(UnitSystem units, QWidget* parent = nullptr);
  ~RecordingPreviewPlot() override;

  // The preview's trace colour (the first recording colour of the Recordings dock is a dark grey
  // that the axis boxes come close to; this teal is the dock's third and nothing else's).
  static QColor curveColour();

  // Draws the recording's channels (a missing one leaves its panel empty with a note) and
  // `note` (e.g. "first 20 000 lines") in the top panel.
  void setRecording(const Recording& r, const QString& note);
  // Nothing to draw: the panels stay, `message` says why.
  void clear(const QString& message);
  QList<QRect> panelAreas() const;  // in this widget's coordinates, x, yaw, warp
  int pointCount(int panel) const;
  QSize sizeHint() const override { return {560, 330}; }
  QSize minimumSizeHint() const override { return {320, 240}; }

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace rrw::ui
