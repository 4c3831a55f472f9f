#include "plot/fit_curves.hpp"

#include <qcustomplot.h>

#include <map>
#include <utility>

#include "plot/recording_fit_points.hpp"
#include "plot/time_history_plot.hpp"

namespace rrw::ui {

namespace {

int panelOf(Channel c) {
  switch (c) {
    case Channel::X: return TimeHistoryPlot::LateralPanel;
    case Channel::Yaw: return TimeHistoryPlot::YawPanel;
    case Channel::Warp: return TimeHistoryPlot::WarpPanel;
  }
  return TimeHistoryPlot::LateralPanel;
}

// The panels' display units (time_history_plot.cpp): length in the unit system, angles in mrad.
double displayValue(double si, Channel c, UnitSystem units) {
  return c == Channel::X ? fromSi(si, Dimension::Length, units) : si * 1000.0;
}

struct Curve {
  QCPGraph* graph = nullptr;
  std::vector<double> t, v;  // the source's clock, SI
  double shift = 0;
};

}  // namespace

struct FitCurves::Impl {
  TimeHistoryPlot& plot;
  UnitSystem units;
  std::map<std::pair<int, Channel>, Curve> curves;

  void fill(Curve& c, Channel ch) const {
    QVector<double> keys(static_cast<qsizetype>(c.t.size())), values(keys.size());
    for (std::size_t i = 0; i < c.t.size(); ++i) {
      keys[static_cast<qsizetype>(i)] = c.t[i] + c.shift;
      values[static_cast<qsizetype>(i)] = displayValue(c.v[i], ch, units);
    }
    c.graph->setData(keys, values, true);
  }
  // One legend entry for all the curves (they share the look), while any is shown.
  void replot() const {
    QCPLegend* legend = plot.legend();
    bool listed = false;
    for (const auto& [key, c] : curves) {
      c.graph->removeFromLegend(legend);
      if (!listed && c.graph->visible()) listed = c.graph->addToLegend(legend);
    }
    plot.canvas()->replot(QCustomPlot::rpQueuedReplot);
  }
};

FitCurves::FitCurves(TimeHistoryPlot& plot, UnitSystem units)
    : d_(std::make_unique<Impl>(Impl{plot, units, {}})) {}

FitCurves::~FitCurves() = default;

void FitCurves::set(int source, Channel channel, std::vector<double> t, std::vector<double> value,
                    double shift, bool visible) {
  Curve& c = d_->curves[{source, channel}];
  if (!c.graph) {
    QCPAxisRect* rect = d_->plot.panelRect(panelOf(channel));
    c.graph =
        d_->plot.canvas()->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    // Dashed over the traces, with gaps as long as the dashes: it must read through a noisy
    // recording, and a run it fits well (its line under the curve) must still show between.
    QPen pen(recordingFitColour(), 1.8);
    pen.setDashPattern({4.0, 4.0});  // in pen widths
    c.graph->setPen(pen);
    c.graph->setName(QObject::tr("decay fits"));
    c.graph->removeFromLegend();
  }
  c.graph->setVisible(visible);
  c.t = std::move(t);
  c.v = std::move(value);
  c.shift = shift;
  d_->fill(c, channel);
  d_->replot();
}

void FitCurves::setShift(int source, double shift) {
  for (auto& [key, c] : d_->curves)
    if (key.first == source && c.shift != shift) {
      c.shift = shift;
      d_->fill(c, key.second);
    }
  d_->replot();
}

void FitCurves::setVisible(int source, bool visible) {
  for (auto& [key, c] : d_->curves)
    if (key.first == source) c.graph->setVisible(visible);
  d_->replot();
}

void FitCurves::remove(int source) {
  for (auto it = d_->curves.begin(); it != d_->curves.end();) {
    if (it->first.first == source) {
      d_->plot.canvas()->removeGraph(it->second.graph);
      it = d_->curves.erase(it);
    } else {
      ++it;
    }
  }
  d_->replot();
}

void FitCurves::remove(int source, Channel channel) {
  auto it = d_->curves.find({source, channel});
  if (it == d_->curves.end()) return;
  d_->plot.canvas()->removeGraph(it->second.graph);
  d_->curves.erase(it);
  d_->replot();
}

void FitCurves::setUnits(UnitSystem units) {
  if (units == d_->units) return;
  d_->units = units;
  for (auto& [key, c] : d_->curves) d_->fill(c, key.second);
  d_->replot();
}

int FitCurves::pointCount(int source, Channel channel) const {
  auto it = d_->curves.find({source, channel});
  return it == d_->curves.end() ? 0 : it->second.graph->dataCount();
}

}  // namespace rrw::ui
