#include "plot/recording_fit_points.hpp"

#include <qcustomplot.h>

#include <algorithm>
#include <array>

#include "plot/root_locus_plot.hpp"

namespace rrw::ui {

QColor recordingFitColour() { return QColor(0x6a, 0x3d, 0x9a); }

// Index [set][panel]: set 0 the recordings' fits, 1 the runs'; panel 0 zeta, 1 wn.
struct RecordingFitPoints::Impl {
  RootLocusPlot& plot;
  std::array<std::array<QCPGraph*, 2>, 2> graphs{};
  std::array<std::array<QCPErrorBars*, 2>, 2> bars{};
};

RecordingFitPoints::RecordingFitPoints(RootLocusPlot& plot)
    : d_(std::make_unique<Impl>(Impl{plot, {}, {}})) {
  const QColor c = recordingFitColour();
  // The runs' open diamonds first, larger and unfilled, so that a recording's filled diamond at
  // the same speed (its simulation's fit) sits inside one and both show.
  for (std::size_t set : {std::size_t{1}, std::size_t{0}})
    for (std::size_t k = 0; k < 2; ++k) {
      QCPAxisRect* r =
          plot.panelRect(k == 0 ? RootLocusPlot::DampingPanel : RootLocusPlot::FrequencyPanel);
      QCPGraph* g = plot.canvas()->addGraph(r->axis(QCPAxis::atBottom), r->axis(QCPAxis::atLeft));
      g->setLineStyle(QCPGraph::lsNone);
      g->setScatterStyle(set == 0 ? QCPScatterStyle(QCPScatterStyle::ssDiamond, c, c, 9)
                                  : QCPScatterStyle(QCPScatterStyle::ssDiamond, QPen(c, 1.8),
                                                    QBrush(Qt::NoBrush), 14));
      g->setPen(QPen(c));
      g->setName(set == 0 ? QObject::tr("recording fits (95%)") : QObject::tr("run fits (95%)"));
      g->removeFromLegend();
      auto* bars = new QCPErrorBars(r->axis(QCPAxis::atBottom), r->axis(QCPAxis::atLeft));
      bars->removeFromLegend();
      bars->setDataPlottable(g);
      bars->setPen(QPen(c, 1.5));
      bars->setWhiskerWidth(7);
      d_->graphs[set][k] = g;
      d_->bars[set][k] = bars;
    }
}

RecordingFitPoints::~RecordingFitPoints() = default;

void RecordingFitPoints::setPoints(const QList<RecordingFitPoint>& points, UnitSystem units) {
  QCPLegend* legend = d_->plot.legend();
  for (std::size_t set = 0; set < 2; ++set) {
    bool any = false;
    for (std::size_t k = 0; k < 2; ++k) {
      QVector<double> keys, values, errors;
      for (const RecordingFitPoint& p : points) {
        if (p.simulated != (set == 1)) continue;
        keys << fromSi(p.speed, Dimension::Speed, units);
        values << (k == 0 ? p.zeta : p.wn);
        errors << (k == 0 ? p.zetaHalfWidth : p.wnHalfWidth);
      }
      any = !keys.isEmpty();
      d_->graphs[set][k]->setData(keys, values);
      d_->bars[set][k]->setData(errors);
      // Keep the points and their bars in view (the locus fits its axes to the model and tables).
      QCPAxis* y = d_->graphs[set][k]->valueAxis();
      QCPRange range = y->range();
      for (qsizetype i = 0; i < values.size(); ++i) {
        const double pad = 0.05 * range.size();
        range.lower = std::min(range.lower, values[i] - errors[i] - pad);
        range.upper = std::max(range.upper, values[i] + errors[i] + pad);
      }
      y->setRange(range);
    }
    QCPGraph* g = d_->graphs[set][0];
    if (!any)
      g->removeFromLegend(legend);
    else if (!legend->hasItemWithPlottable(g))
      g->addToLegend(legend);
  }
  d_->plot.canvas()->replot(QCustomPlot::rpQueuedReplot);
}

int RecordingFitPoints::pointCount() const { return d_->graphs[0][0]->dataCount(); }
int RecordingFitPoints::simulatedPointCount() const { return d_->graphs[1][0]->dataCount(); }

}  // namespace rrw::ui
