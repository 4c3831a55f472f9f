#include "plot/live_scroll_plot.hpp"

#include <qcustomplot.h>

#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "model/palette.hpp"
#include "plot/plot_canvas.hpp"

namespace rrw::ui {

struct LiveScrollPlot::Impl {
  QCustomPlot* plot = nullptr;
  QCPAxisRect* rects[2] = {nullptr, nullptr};
  QCPGraph* traces[2] = {nullptr, nullptr};
  QCPItemStraightLine* clearanceUp = nullptr;
  QCPItemStraightLine* clearanceDown = nullptr;
  QCPItemStraightLine* critical = nullptr;
  QCPItemText* flangeText = nullptr;
  QCPItemText* criticalText = nullptr;
  double clearance = std::numeric_limits<double>::quiet_NaN();
  double criticalSpeed = std::numeric_limits<double>::quiet_NaN();
};

QColor LiveScrollPlot::traceColour(Panel p) {
  return p == LateralPanel ? runColour(0) : runColour(1);
}
QColor LiveScrollPlot::referenceColour() { return criticalColour(); }

LiveScrollPlot::LiveScrollPlot(QWidget* parent) : QWidget(parent), d_(std::make_unique<Impl>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  d_->plot = new PlotCanvas(this);
  layout->addWidget(d_->plot);
  QCustomPlot* plot = d_->plot;
  plot->plotLayout()->clear();
  // Plain lines, no antialiasing: cheap to redraw at the live rate (STYLE-ANCHORS: decimate).
  plot->setNotAntialiasedElements(QCP::aeAll);
  for (int i = 0; i < 2; ++i) {
    auto* rect = new QCPAxisRect(plot);
    plot->plotLayout()->addElement(i, 0, rect);
    rect->setupFullAxesBox(true);
    d_->rects[i] = rect;
    auto* g = plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    QPen pen(traceColour(static_cast<Panel>(i)));
    pen.setWidth(3);
    g->setPen(pen);
    g->setAdaptiveSampling(true);
    d_->traces[i] = g;
  }
  auto* group = new QCPMarginGroup(plot);
  for (auto* rect : d_->rects) rect->setMarginGroup(QCP::msLeft | QCP::msRight, group);
  auto refLine = [&](QCPAxisRect* rect) {
    auto* line = new QCPItemStraightLine(plot);
    line->setClipAxisRect(rect);
    for (auto* pos : {line->point1, line->point2})
      pos->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    QPen pen(referenceColour());
    pen.setWidth(2);
    pen.setStyle(Qt::DashLine);
    line->setPen(pen);
    line->setVisible(false);
    return line;
  };
  d_->clearanceUp = refLine(d_->rects[0]);
  d_->clearanceDown = refLine(d_->rects[0]);
  d_->critical = refLine(d_->rects[1]);
  // Say what the dashed lines are, at the panel's left edge just inside the line.
  auto refText = [&](QCPAxisRect* rect, const QString& text) {
    auto* t = new QCPItemText(plot);
    t->setClipAxisRect(rect);
    t->position->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    t->position->setAxisRect(rect);
    t->position->setTypeX(QCPItemPosition::ptAxisRectRatio);
    t->position->setTypeY(QCPItemPosition::ptPlotCoords);
    t->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
    t->setColor(referenceColour());
    t->setText(text);
    t->setVisible(false);
    return t;
  };
  d_->flangeText = refText(d_->rects[0], tr("flange"));
  d_->criticalText = refText(d_->rects[1], tr("linear critical speed"));
  setLabels(tr("lateral x"), tr("roller speed"), 14);
}

LiveScrollPlot::~LiveScrollPlot() = default;

void LiveScrollPlot::setLabels(const QString& lateral, const QString& speed, int pointSize) {
  QFont f = font();
  f.setPointSize(pointSize);
  QFont tick = f;
  tick.setPointSize(std::max(8, pointSize - 3));
  const QString labels[2] = {lateral, speed};
  for (int i = 0; i < 2; ++i) {
    QCPAxisRect* r = d_->rects[i];
    r->axis(QCPAxis::atLeft)->setLabel(labels[i]);
    r->axis(QCPAxis::atBottom)->setLabel(i == 1 ? tr("time (s)") : QString());
    for (auto type : {QCPAxis::atLeft, QCPAxis::atBottom}) {
      r->axis(type)->setLabelFont(f);
      r->axis(type)->setTickLabelFont(tick);
    }
  }
  QFont small = f;
  small.setPointSize(std::max(8, pointSize - 2));
  d_->flangeText->setFont(small);
  d_->criticalText->setFont(small);
  d_->plot->replot(QCustomPlot::rpQueuedReplot);
}

void LiveScrollPlot::setData(const std::vector<double>& t, const std::vector<double>& lateral,
                             const std::vector<double>& speed, double window) {
  const QVector<double> qt(t.begin(), t.end());
  d_->traces[0]->setData(qt, QVector<double>(lateral.begin(), lateral.end()), true);
  d_->traces[1]->setData(qt, QVector<double>(speed.begin(), speed.end()), true);
  const double end = t.empty() ? window : std::max(t.back(), window);
  for (auto* rect : d_->rects) rect->axis(QCPAxis::atBottom)->setRange(end - window, end);
  // Lateral: symmetric about zero, wide enough for the flange clearance, so that a centred truck
  // looks centred and flange contact reaches the dashed lines.
  double big = std::isfinite(d_->clearance) ? 1.25 * d_->clearance : 0;
  for (double v : lateral) big = std::max(big, std::abs(v) * 1.1);
  if (big <= 0) big = 1;
  d_->rects[0]->axis(QCPAxis::atLeft)->setRange(-big, big);
  double lo = std::isfinite(d_->criticalSpeed) ? d_->criticalSpeed : 0, hi = lo;
  for (double v : speed) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  const double pad = std::max(2.0, 0.1 * (hi - lo));
  d_->rects[1]->axis(QCPAxis::atLeft)->setRange(std::max(0.0, lo - pad), hi + pad);
  d_->plot->replot(QCustomPlot::rpQueuedReplot);
}

void LiveScrollPlot::setReferences(double clearance, double criticalSpeed) {
  d_->clearance = clearance;
  d_->criticalSpeed = criticalSpeed;
  const bool c = std::isfinite(clearance);
  d_->clearanceUp->setVisible(c);
  d_->clearanceDown->setVisible(c);
  if (c) {
    d_->clearanceUp->point1->setCoords(0, clearance);
    d_->clearanceUp->point2->setCoords(1, clearance);
    d_->clearanceDown->point1->setCoords(0, -clearance);
    d_->clearanceDown->point2->setCoords(1, -clearance);
    d_->flangeText->position->setCoords(0.01, clearance);
  }
  d_->flangeText->setVisible(c);
  const bool v = std::isfinite(criticalSpeed);
  d_->critical->setVisible(v);
  if (v) {
    d_->critical->point1->setCoords(0, criticalSpeed);
    d_->critical->point2->setCoords(1, criticalSpeed);
    d_->criticalText->position->setCoords(0.01, criticalSpeed);
  }
  d_->criticalText->setVisible(v);
  d_->plot->replot(QCustomPlot::rpQueuedReplot);
}

int LiveScrollPlot::pointCount(Panel p) const { return d_->traces[p]->dataCount(); }

QList<QRect> LiveScrollPlot::panelAreas() const {
  QList<QRect> out;
  for (auto* rect : d_->rects) out << rect->rect().translated(d_->plot->pos());
  return out;
}

}  // namespace rrw::ui
