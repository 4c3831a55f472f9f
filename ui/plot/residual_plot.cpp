#include "plot/residual_plot.hpp"

#include <qcustomplot.h>
#include "plot/plot_canvas.hpp"

#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace rrw::ui {

struct ResidualPlot::Impl {
  QCustomPlot* plot = nullptr;
  QCPGraph* graph = nullptr;
  QCPItemText* note = nullptr;
};

ResidualPlot::ResidualPlot(QWidget* parent) : QWidget(parent), d_(std::make_unique<Impl>()) {
  d_->plot = new PlotCanvas(this);
  d_->plot->setObjectName(QStringLiteral("residualCanvas"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(d_->plot);
  QCPAxisRect* rect = d_->plot->axisRect();
  rect->setupFullAxesBox(true);
  rect->setRangeZoom(Qt::Horizontal);
  d_->plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  QFont small = d_->plot->font();
  small.setPointSizeF(std::max(7.0, small.pointSizeF() - 1));
  for (QCPAxis* a : {d_->plot->xAxis, d_->plot->yAxis}) {
    a->setTickLabelFont(small);
    a->setLabelFont(small);
    a->grid()->setPen(QPen(QColor(0xdd, 0xdd, 0xdd), 0, Qt::DotLine));
  }
  d_->plot->xAxis->setLabel(tr("time t (s)"));
  // The zero line: a residual is judged against it.
  d_->plot->yAxis->grid()->setZeroLinePen(QPen(QColor(0x88, 0x88, 0x88), 1));
  d_->graph = d_->plot->addGraph();
  d_->note = new QCPItemText(d_->plot);
  d_->note->position->setType(QCPItemPosition::ptAxisRectRatio);
  d_->note->position->setCoords(0.99, 0.04);
  d_->note->setPositionAlignment(Qt::AlignRight | Qt::AlignTop);
  d_->note->setTextAlignment(Qt::AlignRight);
  d_->note->setBrush(QColor(255, 255, 255, 220));
  d_->note->setPadding(QMargins(3, 1, 3, 1));
  d_->note->setFont(small);
  d_->note->setClipToAxisRect(false);
  connect(d_->plot, &QCustomPlot::mouseDoubleClick, this, [this](QMouseEvent*) {
    d_->plot->rescaleAxes();
    d_->plot->replot(QCustomPlot::rpQueuedReplot);
  });
  clear(tr("Import a recording and pick a run"));
}

ResidualPlot::~ResidualPlot() = default;

void ResidualPlot::setResidual(const std::vector<double>& t, const std::vector<double>& value,
                               const QString& unit, const QString& note, const QColor& colour) {
  QVector<double> keys(t.begin(), t.end()), values(value.begin(), value.end());
  d_->graph->setData(keys, values, true);
  d_->graph->setPen(QPen(colour, 1));
  d_->plot->yAxis->setLabel(tr("rec − sim (%1)").arg(unit));
  d_->note->setText(note);
  d_->note->setColor(Qt::black);
  if (!t.empty()) {
    d_->plot->xAxis->setRange(t.front(), t.back());
    const auto [lo, hi] = std::minmax_element(value.begin(), value.end());
    const double m = std::max({std::abs(*lo), std::abs(*hi), 1e-12});
    d_->plot->yAxis->setRange(-1.08 * m, 1.08 * m);  // symmetric: the zero line in the middle
  }
  d_->plot->replot(QCustomPlot::rpQueuedReplot);
}

void ResidualPlot::clear(const QString& message) {
  d_->graph->data()->clear();
  d_->plot->yAxis->setLabel(tr("rec − sim"));
  d_->note->setText(message);
  d_->note->setColor(QColor(0x66, 0x66, 0x66));
  d_->plot->replot(QCustomPlot::rpQueuedReplot);
}

QRect ResidualPlot::plotArea() const {
  const QRect r = d_->plot->axisRect()->rect();
  return QRect(d_->plot->mapTo(this, r.topLeft()), r.size());
}

int ResidualPlot::pointCount() const { return d_->graph->dataCount(); }

}  // namespace rrw::ui
