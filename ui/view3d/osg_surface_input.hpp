// Mouse and wheel input on a GL surface, handed to its host as value-typed jobs: the one
// translation every surface shares (the host may live on another thread, so no Qt event is
// kept past the handler).
#pragma once

#include <QMouseEvent>
#include <QWheelEvent>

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

// A QWidget or QWindow (`Base`) whose mouse and wheel events go to the SurfaceInput that input()
// returns: the surfaces' one set of handlers.
template <class Base>
class ForwardsInput : public Base {
 public:
  using Base::Base;

 protected:
  virtual SurfaceInput input() = 0;
  void mousePressEvent(QMouseEvent* e) override { input().press(e); }
  void mouseReleaseEvent(QMouseEvent* e) override { input().release(e); }
  void mouseMoveEvent(QMouseEvent* e) override { input().move(e); }
  void mouseDoubleClickEvent(QMouseEvent* e) override { input().doubleClick(e); }
  void wheelEvent(QWheelEvent* e) override { input().wheel(e); }
};

}  // namespace rrw::ui
