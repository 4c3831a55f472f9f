#include "plot/time_panels.hpp"

#include <qcustomplot.h>

#include <QMouseEvent>
#include <QWheelEvent>

#include "plot/shared_time_axis.hpp"

namespace rrw::ui {

namespace {
// A press and release further apart than this (Manhattan pixels) was a pan, not a click.
constexpr int kClickSlopPx = 3;
}  // namespace

void TimePanels::handleMouse(QCustomPlot* canvas, SharedTimeAxis& time, QCPAxis* timeAxis,
                             std::function<void(QMouseEvent*)> onMove) {
  connect(canvas, &QCustomPlot::mousePress, this, [this](QMouseEvent* e) { pressPos_ = e->pos(); });
  connect(canvas, &QCustomPlot::mouseWheel, this,
          [&time](QWheelEvent*) { time.setUserView(true); });
  connect(canvas, &QCustomPlot::mouseMove, this,
          [this, &time, onMove = std::move(onMove)](QMouseEvent* e) {
            if ((e->buttons() & Qt::LeftButton) &&
                (e->pos() - pressPos_).manhattanLength() > kClickSlopPx)
              time.setUserView(true);
            if (onMove) onMove(e);
          });
  connect(canvas, &QCustomPlot::mouseRelease, this, [this, timeAxis](QMouseEvent* e) {
    if ((e->pos() - pressPos_).manhattanLength() > kClickSlopPx || e->button() != Qt::LeftButton)
      return;
    const double t = timeAxis->pixelToCoord(e->pos().x());
    setTimeCursor(t);
    emit timeCursorMoved(t);
  });
  connect(canvas, &QCustomPlot::mouseDoubleClick, this, [this](QMouseEvent*) {
    resetView();
    emit viewResetByUser();
  });
}

}  // namespace rrw::ui
