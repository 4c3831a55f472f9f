// The live rig's scrolling plots: lateral displacement with the flange clearance marked, and the
// roller speed with the linear critical speed marked, over a bounded time window that ends at the
// newest sample. A plain-Qt interface; only the .cpp knows QCustomPlot.
#pragma once

#include <QList>
#include <QRect>
#include <QWidget>
#include <memory>
#include <vector>

namespace rrw::ui {

class LiveScrollPlot : public QWidget {
  Q_OBJECT

 public:
  explicit LiveScrollPlot(QWidget* parent = nullptr);
  ~LiveScrollPlot() override;

  enum Panel { LateralPanel = 0, SpeedPanel = 1 };

  // Axis titles (with their display units) and the font size for a lecture hall.
  void setLabels(const QString& lateral, const QString& speed, int pointSize);
  // The whole visible window, already in display units: times (s), lateral displacement, roller
  // speed. `window` (s) is the width of the time axis; it ends at t.back().
  void setData(const std::vector<double>& t, const std::vector<double>& lateral,
               const std::vector<double>& speed, double window);
  // Dashed reference lines: +-clearance in the lateral panel, the critical speed in the speed
  // panel (NaN for none).
  void setReferences(double clearance, double criticalSpeed);

  // For tests: points in a panel's trace, the panels' plot areas in this widget's coordinates,
  // and the trace colours (the pixel checks look for them).
  int pointCount(Panel p) const;
  QList<QRect> panelAreas() const;
  static QColor traceColour(Panel p);
  static QColor referenceColour();

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace rrw::ui
