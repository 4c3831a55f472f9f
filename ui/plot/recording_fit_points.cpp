#include "recording_fit_points.hpp"

#include <qcustomplot.h>

#include <algorithm>
#include <array>

#include "root_locus_plot.hpp"

namespace rrw::ui {

QColor recordingFitColour() { return QColor(0x6a, 0x3d, 0x9a); }

struct RecordingFitPoints::Impl {
  RootLocusPlot& plot;
  std::array<QCPGraph*, 2> graphs{};
  std::array<QCPErrorBars*, 2> bars{};
};

RecordingFitPoints::RecordingFitPoints(RootLocusPlot& plot)
    : d_(std::make_unique<Impl>(Impl{plot, {}, {}})) {
  for (std::size_t k = 0; k < 2; ++k) {
    QCPAxisRect* r =
        plot.panelRect(k == 0 ? RootLocusPlot::DampingPanel : RootLocusPlot::FrequencyPanel);
    QCPGraph* g = plot.canvas()->addGraph(r->axis(QCPAxis::atBottom), r->axis(QCPAxis::atLeft));
    g->setLineStyle(QCPGraph::lsNone);
    g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDiamond, recordingFitColour(),
                                       recordingFitColour(), 9));
    g->setPen(QPen(recordingFitColour()));
    g->setName(QObject::tr("recording fits (95%)"));
    g->removeFromLegend();
    auto* bars = new QCPErrorBars(r->axis(QCPAxis::atBottom), r->axis(QCPAxis::atLeft));
    bars->removeFromLegend();
    bars->setDataPlottable(g);
    bars->setPen(QPen(recordingFitColour(), 1.5));
    bars->setWhiskerWidth(7);
    d_->graphs[k] = g;
    d_->bars[k] = bars;
  }
}

RecordingFitPoints::~RecordingFitPoints() = default;

void RecordingFitPoints::setPoints(const QList<RecordingFitPoint>& points, UnitSystem units) {
  for (std::size_t k = 0; k < 2; ++k) {
    QVector<double> keys, values, errors;
    for (const RecordingFitPoint& p : points) {
      keys << fromSi(p.speed, Dimension::Speed, units);
      values << (k == 0 ? p.zeta : p.wn);
      errors << (k == 0 ? p.zetaHalfWidth : p.wnHalfWidth);
    }
    d_->graphs[k]->setData(keys, values);
    d_->bars[k]->setData(errors);
    // Keep the points and their bars in view (the locus fits its axes to the model and tables).
    QCPAxis* y = d_->graphs[k]->valueAxis();
    QCPRange range = y->range();
    for (qsizetype i = 0; i < values.size(); ++i) {
      const double pad = 0.05 * range.size();
      range.lower = std::min(range.lower, values[i] - errors[i] - pad);
      range.upper = std::max(range.upper, values[i] + errors[i] + pad);
    }
    y->setRange(range);
  }
  QCPLegend* legend = d_->plot.legend();
  if (points.isEmpty())
    d_->graphs[0]->removeFromLegend(legend);
  else if (!legend->hasItemWithPlottable(d_->graphs[0]))
    d_->graphs[0]->addToLegend(legend);
  d_->plot.canvas()->replot(QCustomPlot::rpQueuedReplot);
}

int RecordingFitPoints::pointCount() const { return d_->graphs[0]->dataCount(); }

}  // namespace rrw::ui
