// Mouse and wheel input on a GL surface, handed to its host as value-typed jobs: the one
// translation every surface shares (the host may live on another thread, so no Qt event is
// kept past the handler).
#pragma once

class QMouseEvent;
class QWheelEvent;

namespace rrw::ui {

class OsgSurface;
struct SurfaceHooks;

struct SurfaceInput {
  OsgSurface& surface;
  const SurfaceHooks& hooks;

  void press(QMouseEvent* e);
  void release(QMouseEvent* e);
  void move(QMouseEvent* e);
  void doubleClick(QMouseEvent* e);  // back to the home view
  void wheel(QWheelEvent* e);
};

}  // namespace rrw::ui
