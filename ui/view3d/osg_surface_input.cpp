#include "view3d/osg_surface_input.hpp"

#include <QMouseEvent>
#include <QWheelEvent>

#include "view3d/osg_surfaces.hpp"

namespace rrw::ui {

void SurfaceInput::press(QMouseEvent* e) {
  if (hooks.pressed) hooks.pressed();
  const QPointF at = e->position() * surface.devicePixelRatio();
  const Qt::MouseButton button = e->button();
  surface.post([at, button](OsgViewerHost& host) { host.pointerPress(at, button); });
  surface.requestFrame();
}

void SurfaceInput::release(QMouseEvent* e) {
  const QPointF at = e->position() * surface.devicePixelRatio();
  const Qt::MouseButton button = e->button();
  surface.post([at, button](OsgViewerHost& host) { host.pointerRelease(at, button); });
  surface.requestFrame();
}

void SurfaceInput::move(QMouseEvent* e) {
  const QPointF at = e->position() * surface.devicePixelRatio();
  surface.post([at](OsgViewerHost& host) { host.pointerMove(at); });
  surface.requestFrame();
  // A move with a button down drags the camera (orbit, pan or zoom).
  if (e->buttons() != Qt::NoButton && hooks.cameraMovedByUser) hooks.cameraMovedByUser();
}

void SurfaceInput::doubleClick(QMouseEvent* e) {
  surface.post([](OsgViewerHost& host) { host.home(); });
  surface.requestFrame();
  e->accept();
  if (hooks.cameraMovedByUser) hooks.cameraMovedByUser();
}

void SurfaceInput::wheel(QWheelEvent* e) {
  const int dy = e->angleDelta().y();
  if (dy == 0) return;
  surface.post([dy](OsgViewerHost& host) { host.scroll(dy); });
  surface.requestFrame();
  if (hooks.cameraMovedByUser) hooks.cameraMovedByUser();
}

}  // namespace rrw::ui
