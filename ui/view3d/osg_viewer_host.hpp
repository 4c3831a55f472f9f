// The OpenSceneGraph side of the 3D view, shared by the two GL surfaces that can host it (a
// QOpenGLWindow drawing straight to its window, or a QOpenGLWidget drawing into an FBO that Qt
// composites): an embedded graphics window, a single-threaded viewer, an orbit manipulator about a
// vertical axis, and the translation of Qt input events into OSG's.
//
// The host owns no GL context. Every call marked "context current" must be made with the
// surface's context current; the viewer is created in the surface's initialisation and released
// before its context goes away. The manipulator and the scene outlive viewers, so the camera stays
// where it was when the context is re-created.
#pragma once

#include <QColor>
#include <QPointF>
#include <QSizeF>
#include <QVector3D>
#include <memory>
#include <optional>

class QElapsedTimer;
class QKeyEvent;
class QMouseEvent;
class QWheelEvent;

namespace osg {
class Node;
}

namespace rrw::ui {

// Where the camera is and what it looks at, in scene coordinates.
struct CameraPose {
  QVector3D eye;
  QVector3D centre;
  QVector3D up;
};

class OsgViewerHost {
 public:
  OsgViewerHost();
  ~OsgViewerHost();
  OsgViewerHost(const OsgViewerHost&) = delete;
  OsgViewerHost& operator=(const OsgViewerHost&) = delete;

  // Context current. A previous viewer should have been released with its own context current
  // (the surfaces do it on QOpenGLContext::aboutToBeDestroyed); one still held is dropped here.
  void createViewer(int pixelWidth, int pixelHeight);
  // Context current: the viewer closes its graphics window, which releases the scene's GL objects.
  void releaseViewer();
  bool hasViewer() const;

  void resize(int pixelWidth, int pixelHeight);
  int pixelWidth() const;
  int pixelHeight() const;

  // Context current: draws one frame into framebuffer `fbo` (0: the window's own). With
  // `opaqueAlpha` it then sets alpha to 1 (text blending leaves it below 1, which grabs and
  // compositors show as fringes); a target without alpha does not need it, and under llvmpipe the
  // masked clear is a pass over every pixel.
  void frame(unsigned fbo, bool opaqueAlpha = true);
  long long framesDrawn() const;
  // The clock frame() reads its start time from (the owner's); lastFrameStartMs() is on it.
  void setClock(const QElapsedTimer* clock);
  double lastFrameStartMs() const;

  void setSceneData(osg::Node* scene);
  void setHomePose(const CameraPose& pose);
  void home();
  void setCameraPose(const CameraPose& pose);
  CameraPose cameraPose() const;
  void setClearColour(const QColor& colour);
  void setHeadlight(bool on);

  // Where a scene point lands on a surface of `logical` size, in logical pixels from the top left;
  // nothing if it is behind the camera.
  std::optional<QPointF> project(const QVector3D& point, QSizeF logical) const;

  // Input, with `dpr` the surface's device-pixel ratio. Each returns true when the event reached
  // the viewer (a frame is due); `movedCamera` is set when the user moved the camera.
  bool mousePress(const QMouseEvent& e, double dpr);
  bool mouseRelease(const QMouseEvent& e, double dpr);
  bool mouseMove(const QMouseEvent& e, double dpr, bool& movedCamera);
  bool wheel(const QWheelEvent& e);
  // False for keys the manipulator does not bind (only Space: home), which the caller passes on.
  bool keyPress(const QKeyEvent& e);
  bool keyRelease(const QKeyEvent& e);

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace rrw::ui
