#include "plot/recording_overlay.hpp"

#include <qcustomplot.h>

#include <algorithm>
#include <array>
#include <limits>
#include <map>

#include "plot/time_history_plot.hpp"

namespace rrw::ui {

namespace {

// The panels' display units (time_history_plot.cpp): length in the unit system, angles in mrad.
double displayValue(double si, int panel, UnitSystem units) {
  return panel == TimeHistoryPlot::LateralPanel ? fromSi(si, Dimension::Length, units)
                                                : si * 1000.0;
}

Channel panelChannel(int panel) {
  switch (panel) {
    case TimeHistoryPlot::LateralPanel: return Channel::X;
    case TimeHistoryPlot::YawPanel: return Channel::Yaw;
    default: return Channel::Warp;
  }
}

struct Traces {
  std::shared_ptr<const Recording> data;
  std::array<QCPGraph*, TimeHistoryPlot::PanelCount> graphs{};
  std::array<double, TimeHistoryPlot::PanelCount> lo{}, hi{};  // display units
  QString label;
  double shift = 0;
  bool visible = true;
};

// Shift + drag: consumed before QCustomPlot sees it, so the plot does not pan meanwhile.
class ShiftDragFilter : public QObject {
 public:
  ShiftDragFilter(TimeHistoryPlot& plot, std::function<int()> target,
                  std::function<double(int)> shiftOf, std::function<void(int, double)> onShift)
      : plot_(plot),
        target_(std::move(target)),
        shiftOf_(std::move(shiftOf)),
        onShift_(std::move(onShift)) {}

  bool eventFilter(QObject* watched, QEvent* event) override {
    const auto type = event->type();
    if (type != QEvent::MouseButtonPress && type != QEvent::MouseMove &&
        type != QEvent::MouseButtonRelease)
      return QObject::eventFilter(watched, event);
    auto* e = static_cast<QMouseEvent*>(event);
    QCPAxis* time = plot_.panelRect(0)->axis(QCPAxis::atBottom);
    if (type == QEvent::MouseButtonPress) {
      if (e->button() != Qt::LeftButton || !(e->modifiers() & Qt::ShiftModifier)) return false;
      id_ = target_();
      if (id_ == 0) return false;
      bool inside = false;
      for (int p = 0; p < TimeHistoryPlot::PanelCount; ++p)
        inside = inside || plot_.panelRect(p)->rect().contains(e->pos());
      if (!inside) return false;
      dragging_ = true;
      // Seconds per pixel as the axis is now: the view refits while the recording moves, and
      // the drag must follow the mouse, not the moving axis.
      secondsPerPixel_ = time->pixelToCoord(1.0) - time->pixelToCoord(0.0);
      startX_ = e->position().x();
      startShift_ = shiftOf_(id_);
      return true;
    }
    if (!dragging_) return false;
    onShift_(id_, startShift_ + (e->position().x() - startX_) * secondsPerPixel_);
    if (type == QEvent::MouseButtonRelease) dragging_ = false;
    return true;
  }

 private:
  TimeHistoryPlot& plot_;
  std::function<int()> target_;
  std::function<double(int)> shiftOf_;
  std::function<void(int, double)> onShift_;
  bool dragging_ = false;
  int id_ = 0;
  double startX_ = 0, secondsPerPixel_ = 0, startShift_ = 0;
};

}  // namespace

struct RecordingOverlay::Impl {
  TimeHistoryPlot& plot;
  UnitSystem units;
  std::map<int, Traces> traces;
  std::unique_ptr<ShiftDragFilter> drag;

  QCustomPlot* canvas() const { return plot.canvas(); }
  void fill(Traces& tr);
  void publishExtent();
};

void RecordingOverlay::Impl::fill(Traces& tr) {
  const Recording& r = *tr.data;
  const std::size_t n = r.size();
  for (int p = 0; p < TimeHistoryPlot::PanelCount; ++p) {
    QCPGraph* g = tr.graphs[static_cast<std::size_t>(p)];
    const Channel c = panelChannel(p);
    tr.lo[static_cast<std::size_t>(p)] = std::numeric_limits<double>::infinity();
    tr.hi[static_cast<std::size_t>(p)] = -std::numeric_limits<double>::infinity();
    if (!g) continue;
    const std::vector<double>& v = r.channel(c);
    QVector<double> keys, values;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    if (n <= kFullResolutionSamples) {
      keys.resize(static_cast<qsizetype>(n));
      values.resize(static_cast<qsizetype>(n));
      for (std::size_t i = 0; i < n; ++i) {
        const double y = displayValue(v[i], p, units);
        keys[static_cast<qsizetype>(i)] = r.t[i] + tr.shift;
        values[static_cast<qsizetype>(i)] = y;
        lo = std::min(lo, y);
        hi = std::max(hi, y);
      }
    } else {
      // Min and max of each bucket, in time order: every excursion stays visible.
      const std::size_t per = (n + kEnvelopeBuckets - 1) / kEnvelopeBuckets;
      keys.reserve(2 * kEnvelopeBuckets);
      values.reserve(2 * kEnvelopeBuckets);
      for (std::size_t b = 0; b < n; b += per) {
        const std::size_t e = std::min(n, b + per);
        std::size_t iMin = b, iMax = b;
        for (std::size_t i = b; i < e; ++i) {
          if (v[i] < v[iMin]) iMin = i;
          if (v[i] > v[iMax]) iMax = i;
        }
        for (std::size_t i : {std::min(iMin, iMax), std::max(iMin, iMax)}) {
          keys << r.t[i] + tr.shift;
          values << displayValue(v[i], p, units);
        }
        lo = std::min(lo, displayValue(v[iMin], p, units));
        hi = std::max(hi, displayValue(v[iMax], p, units));
      }
    }
    g->setData(keys, values, true);
    tr.lo[static_cast<std::size_t>(p)] = std::min(lo, hi);
    tr.hi[static_cast<std::size_t>(p)] = std::max(lo, hi);
  }
}

void RecordingOverlay::Impl::publishExtent() {
  TimeHistoryPlot::OverlayExtent e;
  e.t0 = std::numeric_limits<double>::infinity();
  e.t1 = -e.t0;
  e.lo.fill(std::numeric_limits<double>::infinity());
  e.hi.fill(-std::numeric_limits<double>::infinity());
  for (const auto& [id, tr] : traces) {
    if (!tr.visible || tr.data->size() == 0) continue;
    e.valid = true;
    e.t0 = std::min(e.t0, tr.data->t.front() + tr.shift);
    e.t1 = std::max(e.t1, tr.data->t.back() + tr.shift);
    for (std::size_t p = 0; p < e.lo.size(); ++p) {
      e.lo[p] = std::min(e.lo[p], tr.lo[p]);
      e.hi[p] = std::max(e.hi[p], tr.hi[p]);
    }
  }
  // A panel no recording draws in (a LAT file has no yaw) asks only for its zero line.
  for (std::size_t p = 0; p < e.lo.size(); ++p)
    if (e.lo[p] > e.hi[p]) e.lo[p] = e.hi[p] = 0;
  if (!e.valid) e = {};
  plot.setOverlayExtent(e);
}

RecordingOverlay::RecordingOverlay(TimeHistoryPlot& plot, UnitSystem units)
    : d_(std::make_unique<Impl>(Impl{plot, units, {}, {}})) {
  // Recordings under the runs: the measured trace is noisy and would hide the simulated line.
  QCustomPlot* c = plot.canvas();
  if (!c->layer(QStringLiteral("recordings")))
    c->addLayer(QStringLiteral("recordings"), c->layer(QStringLiteral("main")),
                QCustomPlot::limBelow);
}

RecordingOverlay::~RecordingOverlay() {
  if (d_->drag) d_->canvas()->removeEventFilter(d_->drag.get());
}

void RecordingOverlay::enableShiftDrag(std::function<int()> target,
                                       std::function<void(int, double)> onShift) {
  if (d_->drag) d_->canvas()->removeEventFilter(d_->drag.get());
  d_->drag = std::make_unique<ShiftDragFilter>(
      d_->plot, std::move(target),
      [this](int id) {
        auto it = d_->traces.find(id);
        return it == d_->traces.end() ? 0.0 : it->second.shift;
      },
      std::move(onShift));
  d_->canvas()->installEventFilter(d_->drag.get());
}

void RecordingOverlay::set(int id, const QString& label, const QColor& colour,
                           std::shared_ptr<const Recording> data, double shift, bool visible) {
  remove(id);
  Traces tr;
  tr.data = std::move(data);
  tr.label = label;
  tr.shift = shift;
  tr.visible = visible;
  bool inLegend = false;
  for (int p = 0; p < TimeHistoryPlot::PanelCount; ++p) {
    if (!tr.data->has(panelChannel(p))) continue;
    QCPAxisRect* rect = d_->plot.panelRect(p);
    QCPGraph* g =
        d_->canvas()->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    g->setName(label);
    g->setLayer(QStringLiteral("recordings"));
    // Thin and solid: a noisy measured trace under the simulated ones' 1.5 px lines.
    g->setPen(QPen(colour, 1.0));
    g->setAdaptiveSampling(true);
    g->setVisible(visible);
    g->removeFromLegend();
    if (!inLegend && visible) {
      g->addToLegend(d_->plot.legend());
      inLegend = true;
    }
    tr.graphs[static_cast<std::size_t>(p)] = g;
  }
  d_->fill(tr);
  d_->traces[id] = std::move(tr);
  d_->publishExtent();
}

void RecordingOverlay::setShift(int id, double shift) {
  auto it = d_->traces.find(id);
  if (it == d_->traces.end() || it->second.shift == shift) return;
  const double delta = shift - it->second.shift;
  it->second.shift = shift;
  for (QCPGraph* g : it->second.graphs) {
    if (!g) continue;
    auto points = g->data();
    for (auto p = points->begin(); p != points->end(); ++p) p->key += delta;
  }
  d_->publishExtent();
  d_->canvas()->replot(QCustomPlot::rpQueuedReplot);
}

void RecordingOverlay::setVisible(int id, bool visible) {
  auto it = d_->traces.find(id);
  if (it == d_->traces.end()) return;
  it->second.visible = visible;
  bool inLegend = false;
  for (QCPGraph* g : it->second.graphs) {
    if (!g) continue;
    g->setVisible(visible);
    g->removeFromLegend(d_->plot.legend());
    if (visible && !inLegend) {
      g->addToLegend(d_->plot.legend());
      inLegend = true;
    }
  }
  d_->publishExtent();
  d_->canvas()->replot(QCustomPlot::rpQueuedReplot);
}

void RecordingOverlay::remove(int id) {
  auto it = d_->traces.find(id);
  if (it == d_->traces.end()) return;
  for (QCPGraph* g : it->second.graphs)
    if (g) d_->canvas()->removeGraph(g);
  d_->traces.erase(it);
  d_->publishExtent();
  d_->canvas()->replot(QCustomPlot::rpQueuedReplot);
}

void RecordingOverlay::setUnits(UnitSystem units) {
  if (units == d_->units) return;
  d_->units = units;
  for (auto& [id, tr] : d_->traces) d_->fill(tr);
  d_->publishExtent();
  d_->canvas()->replot(QCustomPlot::rpQueuedReplot);
}

void RecordingOverlay::setLabel(int id, const QString& label) {
  auto it = d_->traces.find(id);
  if (it == d_->traces.end()) return;
  it->second.label = label;
  for (QCPGraph* g : it->second.graphs)
    if (g) g->setName(label);
  d_->canvas()->replot(QCustomPlot::rpQueuedReplot);
}

int RecordingOverlay::pointCount(int id, int panel) const {
  auto it = d_->traces.find(id);
  if (it == d_->traces.end()) return 0;
  const QCPGraph* g = it->second.graphs[static_cast<std::size_t>(panel)];
  return g ? g->dataCount() : 0;
}

}  // namespace rrw::ui
