// A plot widget that the overlays of ui/plot draw on (recording_overlay, fit_curves,
// recording_fit_points): its canvas, a panel's axis rect, and the legend entries are added to.
#pragma once

class QCPAxisRect;
class QCPLegend;
class QCustomPlot;

namespace rrw::ui {

class OverlayHost {
 public:
  virtual ~OverlayHost() = default;
  virtual QCustomPlot* canvas() const = 0;
  virtual QCPAxisRect* panelRect(int panel) const = 0;
  virtual QCPLegend* legend() const = 0;
};

}  // namespace rrw::ui
