// The one adapter between Qt and OpenSceneGraph: an OSG 3.6 viewer drawing into a QOpenGLWidget.
//
// The viewer uses an embedded graphics window (Qt owns the GL context), runs single-threaded in
// paintGL, is handed Qt's framebuffer object id before every frame, and is rebuilt when Qt
// re-creates the context (a dock floated or re-docked). Mouse, wheel and keys go to an orbit
// manipulator about a vertical axis. OSG types stay out of this header: callers hand over an
// osg::Node and talk in Qt vectors.
#pragma once

#include <QColor>
#include <QOpenGLWidget>
#include <QPointF>
#include <QVector3D>
#include <memory>
#include <optional>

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

class OsgWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit OsgWidget(QWidget* parent = nullptr);
  ~OsgWidget() override;

  // The graph to draw; the widget keeps a reference. The same node survives context re-creation.
  void setSceneData(osg::Node* scene);

  // The view that home() and a double-click return to.
  void setHomePose(const CameraPose& pose);
  void home();
  void setCameraPose(const CameraPose& pose);
  CameraPose cameraPose() const;

  void setClearColour(const QColor& colour);
  // A light that moves with the camera (OSG's default). Scenes that bring their own lights
  // switch it off.
  void setHeadlight(bool on);

  // Where a scene point lands in the widget, in logical pixels from the top left (as QWidget and
  // QImage::scaled to size() use); nothing if it is behind the camera or no frame was set up yet.
  std::optional<QPointF> project(const QVector3D& point) const;

  // Frames drawn since construction (paintGL calls that reached the viewer).
  long long framesDrawn() const;

 signals:
  // The drawable size changed, in device pixels (overlays sized in pixels follow it).
  void viewportResized(int width, int height);
  // The user moved the camera with mouse, wheel or keys.
  void cameraMovedByUser();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void keyReleaseEvent(QKeyEvent* e) override;

 private:
  void releaseViewer();

  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace rrw::ui
