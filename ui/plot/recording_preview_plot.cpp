#include "plot/recording_preview_plot.hpp"

#include <qcustomplot.h>

#include <QVBoxLayout>
#include <algorithm>
#include <array>

namespace rrw::ui {

namespace {
constexpr int kPanels = 3;
constexpr double kMilli = 1000.0;  // angles in mrad, as on the time-history panels

QString panelLabel(int panel, UnitSystem units) {
  switch (panel) {
    case 0:
      return QObject::tr("x (%1)").arg(
          QString::fromUtf8(unitLabel(Dimension::Length, units).data()));
    case 1: return QObject::tr("yaw (mrad)");
    default: return QObject::tr("warp (mrad)");
  }
}
}  // namespace

struct RecordingPreviewPlot::Impl {
  QCustomPlot* plot = nullptr;
  UnitSystem units;
  std::array<QCPAxisRect*, kPanels> rects{};
  std::array<QCPGraph*, kPanels> graphs{};
  std::array<QCPItemText*, kPanels> notes{};

  QCPItemText* makeNote(QCPAxisRect* rect, QFont font) {
    auto* t = new QCPItemText(plot);
    t->setClipAxisRect(rect);
    t->position->setType(QCPItemPosition::ptAxisRectRatio);
    t->position->setAxisRect(rect);
    t->position->setCoords(0.99, 0.06);
    t->setPositionAlignment(Qt::AlignRight | Qt::AlignTop);
    t->setTextAlignment(Qt::AlignRight);
    t->setBrush(QColor(255, 255, 255, 220));
    t->setPadding(QMargins(3, 1, 3, 1));
    t->setFont(font);
    return t;
  }
};

RecordingPreviewPlot::RecordingPreviewPlot(UnitSystem units, QWidget* parent)
    : QWidget(parent), d_(std::make_unique<Impl>()) {
  d_->units = units;
  d_->plot = new QCustomPlot(this);
  d_->plot->setObjectName(QStringLiteral("recordingPreviewCanvas"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(d_->plot);
  QCustomPlot* plot = d_->plot;
  plot->plotLayout()->clear();
  auto* margins = new QCPMarginGroup(plot);
  QFont small = plot->font();
  small.setPointSizeF(std::max(7.0, small.pointSizeF() - 1));
  for (int p = 0; p < kPanels; ++p) {
    auto* rect = new QCPAxisRect(plot);
    d_->rects[static_cast<std::size_t>(p)] = rect;
    plot->plotLayout()->addElement(p, 0, rect);
    rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    rect->setupFullAxesBox(true);
    QCPAxis* x = rect->axis(QCPAxis::atBottom);
    QCPAxis* y = rect->axis(QCPAxis::atLeft);
    y->setLabel(panelLabel(p, units));
    const bool bottom = p == kPanels - 1;
    x->setTickLabels(bottom);
    if (bottom) x->setLabel(tr("time t (s)"));
    for (QCPAxis* a : {x, y}) {
      a->setTickLabelFont(small);
      a->setLabelFont(small);
      a->grid()->setPen(QPen(QColor(0xdd, 0xdd, 0xdd), 0, Qt::DotLine));
    }
    if (!bottom) rect->setMinimumMargins(QMargins(0, 4, 0, 2));
    auto* graph = plot->addGraph(x, y);
    graph->setPen(QPen(curveColour(), 1));
    graph->setAdaptiveSampling(true);
    d_->graphs[static_cast<std::size_t>(p)] = graph;
    d_->notes[static_cast<std::size_t>(p)] = d_->makeNote(rect, small);
  }
  plot->plotLayout()->setRowSpacing(2);
  clear(tr("No preview yet"));
}

RecordingPreviewPlot::~RecordingPreviewPlot() = default;

QColor RecordingPreviewPlot::curveColour() { return QColor::fromRgb(0x01665e); }

void RecordingPreviewPlot::setRecording(const Recording& r, const QString& note) {
  const double t0 = r.t.empty() ? 0.0 : r.t.front();
  const double t1 = r.t.empty() ? 1.0 : std::max(r.t.back(), t0 + 1e-9);
  for (int p = 0; p < kPanels; ++p) {
    const auto i = static_cast<std::size_t>(p);
    const Channel c = kChannels[i];
    QCPGraph* g = d_->graphs[i];
    QCPItemText* n = d_->notes[i];
    n->setColor(QColor(0x44, 0x44, 0x44));
    n->setText(p == 0 ? note : QString());
    n->setVisible(p == 0 && !note.isEmpty());
    if (!r.has(c)) {
      g->data()->clear();
      n->setText(tr("no %1 column").arg(QString::fromUtf8(channelName(c).data())));
      n->setVisible(true);
      continue;
    }
    const double f = c == Channel::X ? fromSi(1.0, Dimension::Length, d_->units) : kMilli;
    const std::vector<double>& v = r.channel(c);
    QVector<double> keys(r.t.begin(), r.t.end()), values(static_cast<qsizetype>(v.size()));
    for (std::size_t k = 0; k < v.size(); ++k) values[static_cast<qsizetype>(k)] = v[k] * f;
    g->setData(keys, values, true);
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    const double pad = std::max(0.06 * (*hi - *lo), 1e-9 + 1e-6 * std::abs(*hi));
    g->valueAxis()->setRange(*lo - pad, *hi + pad);
    g->keyAxis()->setRange(t0, t1);
  }
  d_->plot->replot(QCustomPlot::rpQueuedReplot);
}

void RecordingPreviewPlot::clear(const QString& message) {
  for (int p = 0; p < kPanels; ++p) {
    const auto i = static_cast<std::size_t>(p);
    d_->graphs[i]->data()->clear();
    d_->notes[i]->setText(p == 0 ? message : QString());
    d_->notes[i]->setColor(QColor(0x99, 0x1b, 0x1b));
    d_->notes[i]->setVisible(p == 0);
  }
  d_->plot->replot(QCustomPlot::rpQueuedReplot);
}

QList<QRect> RecordingPreviewPlot::panelAreas() const {
  QList<QRect> out;
  for (QCPAxisRect* r : d_->rects) {
    const QRect a = r->rect();
    out << QRect(d_->plot->mapTo(this, a.topLeft()), a.size());
  }
  return out;
}

int RecordingPreviewPlot::pointCount(int panel) const {
  return d_->graphs[static_cast<std::size_t>(panel)]->dataCount();
}

}  // namespace rrw::ui
