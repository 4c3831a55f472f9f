// The two GL surfaces that can host the OSG viewer (OsgViewerHost), behind OsgWidget:
//
// - Window: a QOpenGLWindow (NoPartialUpdate) in a QWidget::createWindowContainer. OSG draws
//   straight into the native child window's back buffer and the swap puts it on screen; nothing
//   else is copied. The default: under Mesa's llvmpipe this is what makes the frame rate
//   (docs/performance.md).
// - Widget: a QOpenGLWidget. OSG draws into Qt's FBO, which Qt then composites with the rest of
//   the top-level window's widgets into the window's own back buffer on every frame. Kept for
//   platforms without native child windows and for comparison (RRW_VIEW3D_BACKEND=widget).
//
// Both report through SurfaceHooks, so OsgWidget sees one interface.
#pragma once

#include <QImage>
#include <QSurfaceFormat>
#include <functional>
#include <memory>

class QWidget;

namespace rrw::ui {

class OsgViewerHost;

struct SurfaceHooks {
  std::function<void(int width, int height)> resized;  // device pixels
  std::function<void()> cameraMovedByUser;
  std::function<void()> frameSwapped;
  // A mouse button went down on the surface: the owner takes the keyboard focus (the native
  // window of the window backend never holds it; see OsgWidget).
  std::function<void()> pressed;
};

class OsgSurface {
 public:
  virtual ~OsgSurface() = default;
  // The widget to lay out (the container, for the window).
  virtual QWidget* widget() = 0;
  // Schedules a frame (coalesced: several requests before the next paint give one frame).
  virtual void requestFrame() = 0;
  // Draws a frame now and returns it at the surface's device-pixel size; a null image when no GL
  // context exists yet.
  virtual QImage grabFrame() = 0;
  virtual double devicePixelRatio() const = 0;
  // The GL format the surface's context really got (samples, depth), once it has one.
  virtual QSurfaceFormat actualFormat() const = 0;
};

enum class OsgBackend { Window, Widget };

std::unique_ptr<OsgSurface> makeOsgSurface(OsgBackend backend, OsgViewerHost& host,
                                           SurfaceHooks hooks, QWidget* parent);

}  // namespace rrw::ui
