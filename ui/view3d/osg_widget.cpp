#include "osg_widget.hpp"

#include <QElapsedTimer>
#include <QKeyEvent>
#include <QPainter>
#include <QVBoxLayout>

namespace rrw::ui {

struct OsgWidget::Impl {
  OsgBackend backend = OsgBackend::Window;
  OsgViewerHost host;
  std::unique_ptr<OsgSurface> surface;
  QElapsedTimer clock;
  long long framesAtLastSwap = 0;
  double lastFrameMs = 0;
};

OsgWidget::OsgWidget(QWidget* parent, std::optional<OsgBackend> backend)
    : QWidget(parent), d_(std::make_unique<Impl>()) {
  d_->backend = backend.value_or(defaultBackend());
  SurfaceHooks hooks;
  hooks.resized = [this](int w, int h) { emit viewportResized(w, h); };
  hooks.cameraMovedByUser = [this] { emit cameraMovedByUser(); };
  hooks.frameSwapped = [this] {
    d_->lastFrameMs = static_cast<double>(d_->clock.nsecsElapsed()) / 1e6 -
                      d_->host.lastFrameStartMs();
    emit frameSwapped();
  };
  hooks.pressed = [this] { setFocus(Qt::MouseFocusReason); };
  d_->clock.start();
  d_->host.setClock(&d_->clock);
  d_->surface = makeOsgSurface(d_->backend, d_->host, std::move(hooks), this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(d_->surface->widget());
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(d_->surface->widget()->minimumSize());
}

OsgWidget::~OsgWidget() {
  // The surface refers to the host: it goes first (and releases the viewer in its context).
  d_->surface.reset();
}

void OsgWidget::prepareProcess() {
  if (!qEnvironmentVariableIsSet("QT_QPA_UPDATE_IDLE_TIME")) qputenv("QT_QPA_UPDATE_IDLE_TIME", "0");
}

OsgBackend OsgWidget::defaultBackend() {
  return qEnvironmentVariable("RRW_VIEW3D_BACKEND") == QLatin1String("widget")
             ? OsgBackend::Widget
             : OsgBackend::Window;
}

OsgBackend OsgWidget::backend() const { return d_->backend; }

void OsgWidget::setSceneData(osg::Node* scene) {
  d_->host.setSceneData(scene);
  requestFrame();
}

void OsgWidget::setHomePose(const CameraPose& pose) { d_->host.setHomePose(pose); }

void OsgWidget::home() {
  d_->host.home();
  requestFrame();
}

void OsgWidget::setCameraPose(const CameraPose& pose) {
  d_->host.setCameraPose(pose);
  requestFrame();
}

CameraPose OsgWidget::cameraPose() const { return d_->host.cameraPose(); }

void OsgWidget::setClearColour(const QColor& colour) {
  d_->host.setClearColour(colour);
  requestFrame();
}

void OsgWidget::setHeadlight(bool on) {
  d_->host.setHeadlight(on);
  requestFrame();
}

void OsgWidget::requestFrame() { d_->surface->requestFrame(); }

QImage OsgWidget::grabImage() { return d_->surface->grabFrame(); }

std::optional<QPointF> OsgWidget::project(const QVector3D& point) const {
  return d_->host.project(point, QSizeF(size()));
}

long long OsgWidget::framesDrawn() const { return d_->host.framesDrawn(); }

double OsgWidget::lastFrameMs() const { return d_->lastFrameMs; }

QSurfaceFormat OsgWidget::actualFormat() const { return d_->surface->actualFormat(); }

void OsgWidget::keyPressEvent(QKeyEvent* e) {
  if (!d_->host.keyPress(*e)) {
    QWidget::keyPressEvent(e);  // ignored: the parents get it
    return;
  }
  requestFrame();
  emit cameraMovedByUser();
}

void OsgWidget::keyReleaseEvent(QKeyEvent* e) {
  if (!d_->host.keyRelease(*e)) {
    QWidget::keyReleaseEvent(e);
    return;
  }
  requestFrame();
}

QWidget* OsgWidget::surfaceWidget() const { return d_->surface->widget(); }

QImage grabWithOsgViews(QWidget& widget) {
  QImage out = widget.grab().toImage();
  const qreal dpr = out.devicePixelRatio();
  QPainter painter(&out);
  for (OsgWidget* view : widget.findChildren<OsgWidget*>()) {
    if (!view->isVisible() || view->visibleRegion().isEmpty()) continue;
    QImage frame = view->grabImage();
    if (frame.isNull()) continue;
    frame.setDevicePixelRatio(dpr);
    painter.drawImage(QPointF(view->mapTo(&widget, QPoint(0, 0))), frame);
  }
  return out;
}

}  // namespace rrw::ui
