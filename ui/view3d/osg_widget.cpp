#include "osg_widget.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QWheelEvent>
#include <osg/Camera>
#include <osg/Node>
#include <osgGA/EventQueue>
#include <osgGA/OrbitManipulator>
#include <osgViewer/GraphicsWindow>
#include <osgViewer/Viewer>

namespace rrw::ui {
namespace {

constexpr double kFieldOfViewDeg = 30.0;
// Clip planes are recomputed from the scene's bounds every frame (osg's default near/far mode);
// these only seed the first frame.
constexpr double kNear = 0.01, kFar = 100.0;

osg::Vec3d toOsg(const QVector3D& v) { return {v.x(), v.y(), v.z()}; }
QVector3D toQt(const osg::Vec3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

int osgButton(Qt::MouseButton b) {
  switch (b) {
    case Qt::LeftButton:
      return 1;
    case Qt::MiddleButton:
      return 2;
    case Qt::RightButton:
      return 3;
    default:
      return 0;
  }
}

// The manipulator only binds a few keys (space: home); printable keys are enough to forward.
int osgKey(const QKeyEvent* e) {
  if (e->key() == Qt::Key_Space) return osgGA::GUIEventAdapter::KEY_Space;
  const QString text = e->text();
  if (text.size() == 1 && text[0].unicode() < 128) return text[0].unicode();
  return 0;
}

}  // namespace

struct OsgWidget::Impl {
  osg::ref_ptr<osgViewer::Viewer> viewer;
  osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> window;
  // Outlives viewers, so the camera stays where it was when the context is re-created.
  osg::ref_ptr<osgGA::OrbitManipulator> manipulator = new osgGA::OrbitManipulator;
  osg::ref_ptr<osg::Node> scene;
  osg::Vec4 clear{0.86f, 0.89f, 0.93f, 1.0f};
  int pixelWidth = 1, pixelHeight = 1;
  long long frames = 0;
  bool headlight = true;
  QMetaObject::Connection contextGone;

  osgGA::EventQueue* events() const { return window ? window->getEventQueue() : nullptr; }
};

OsgWidget::OsgWidget(QWidget* parent) : QOpenGLWidget(parent), d_(std::make_unique<Impl>()) {
  d_->manipulator->setAllowThrow(false);  // a thrown camera would need frames nobody asked for
  d_->manipulator->setVerticalAxisFixed(true);
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumSize(160, 120);
}

OsgWidget::~OsgWidget() {
  releaseViewer();
  QObject::disconnect(d_->contextGone);
}

void OsgWidget::setSceneData(osg::Node* scene) {
  d_->scene = scene;
  if (d_->viewer) {
    const CameraPose keep = cameraPose();
    d_->viewer->setSceneData(scene);
    setCameraPose(keep);
  }
  update();
}

void OsgWidget::setHomePose(const CameraPose& pose) {
  d_->manipulator->setHomePosition(toOsg(pose.eye), toOsg(pose.centre), toOsg(pose.up));
}

void OsgWidget::home() {
  d_->manipulator->home(0.0);
  update();
}

void OsgWidget::setCameraPose(const CameraPose& pose) {
  d_->manipulator->setTransformation(toOsg(pose.eye), toOsg(pose.centre), toOsg(pose.up));
  update();
}

CameraPose OsgWidget::cameraPose() const {
  osg::Vec3d eye, centre, up;
  d_->manipulator->getTransformation(eye, centre, up);
  return {toQt(eye), toQt(centre), toQt(up)};
}

void OsgWidget::setClearColour(const QColor& c) {
  d_->clear = osg::Vec4(static_cast<float>(c.redF()), static_cast<float>(c.greenF()),
                        static_cast<float>(c.blueF()), 1.0f);
  if (d_->viewer) d_->viewer->getCamera()->setClearColor(d_->clear);
  update();
}

void OsgWidget::setHeadlight(bool on) {
  d_->headlight = on;
  if (d_->viewer) d_->viewer->setLightingMode(on ? osg::View::HEADLIGHT : osg::View::NO_LIGHT);
  update();
}

std::optional<QPointF> OsgWidget::project(const QVector3D& point) const {
  const double aspect = static_cast<double>(d_->pixelWidth) / d_->pixelHeight;
  osg::Matrixd projection;
  projection.makePerspective(kFieldOfViewDeg, aspect, kNear, kFar);
  const osg::Vec4d clip =
      osg::Vec4d(toOsg(point), 1.0) * d_->manipulator->getInverseMatrix() * projection;
  if (clip.w() <= 0) return std::nullopt;
  const double nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
  return QPointF((nx + 1) / 2 * width(), (1 - ny) / 2 * height());
}

long long OsgWidget::framesDrawn() const { return d_->frames; }

void OsgWidget::initializeGL() {
  // A floated dock gives a new context and calls this again: start from a clean viewer.
  releaseViewer();
  QObject::disconnect(d_->contextGone);
  d_->contextGone = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this,
                            &OsgWidget::releaseViewer, Qt::DirectConnection);

  const qreal dpr = devicePixelRatioF();
  d_->pixelWidth = std::max(1, qRound(width() * dpr));
  d_->pixelHeight = std::max(1, qRound(height() * dpr));
  d_->window = new osgViewer::GraphicsWindowEmbedded(0, 0, d_->pixelWidth, d_->pixelHeight);
  d_->window->getEventQueue()->getCurrentEventState()->setMouseYOrientation(
      osgGA::GUIEventAdapter::Y_INCREASING_DOWNWARDS);

  d_->viewer = new osgViewer::Viewer;
  d_->viewer->setThreadingModel(osgViewer::ViewerBase::SingleThreaded);
  d_->viewer->setKeyEventSetsDone(0);
  d_->viewer->setQuitEventSetsDone(false);
  osg::Camera* camera = d_->viewer->getCamera();
  camera->setGraphicsContext(d_->window.get());
  camera->setViewport(0, 0, d_->pixelWidth, d_->pixelHeight);
  camera->setProjectionMatrixAsPerspective(
      kFieldOfViewDeg, static_cast<double>(d_->pixelWidth) / d_->pixelHeight, kNear, kFar);
  camera->setClearColor(d_->clear);
  d_->viewer->setLightingMode(d_->headlight ? osg::View::HEADLIGHT : osg::View::NO_LIGHT);
  // Handing the viewer its scene sends the manipulator home; a re-created context must keep the
  // view the user had.
  const CameraPose keep = cameraPose();
  d_->viewer->setCameraManipulator(d_->manipulator.get(), false);
  d_->viewer->setSceneData(d_->scene.get());
  d_->viewer->realize();
  setCameraPose(keep);
  emit viewportResized(d_->pixelWidth, d_->pixelHeight);
}

void OsgWidget::resizeGL(int w, int h) {
  const qreal dpr = devicePixelRatioF();
  d_->pixelWidth = std::max(1, qRound(w * dpr));
  d_->pixelHeight = std::max(1, qRound(h * dpr));
  if (!d_->window) return;
  d_->window->resized(0, 0, d_->pixelWidth, d_->pixelHeight);
  d_->window->getEventQueue()->windowResize(0, 0, d_->pixelWidth, d_->pixelHeight);
  osg::Camera* camera = d_->viewer->getCamera();
  camera->setViewport(0, 0, d_->pixelWidth, d_->pixelHeight);
  camera->setProjectionMatrixAsPerspective(
      kFieldOfViewDeg, static_cast<double>(d_->pixelWidth) / d_->pixelHeight, kNear, kFar);
  emit viewportResized(d_->pixelWidth, d_->pixelHeight);
}

void OsgWidget::paintGL() {
  if (!d_->viewer) return;
  // Qt may have re-created its framebuffer object since the last frame (every resize does).
  d_->window->setDefaultFboId(defaultFramebufferObject());
  d_->viewer->frame();
  ++d_->frames;
  // Text blending leaves alpha below 1, which QWidget::grab and the compositor show as fringes.
  QOpenGLFunctions* gl = context()->functions();
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0, 0, 0, 1);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void OsgWidget::releaseViewer() {
  if (!d_->viewer) return;
  // The viewer closes its graphics window on destruction, which releases the scene's GL objects:
  // that needs this widget's context current, and must happen before Qt destroys it.
  makeCurrent();
  d_->viewer = nullptr;
  d_->window = nullptr;
  doneCurrent();
}

void OsgWidget::mousePressEvent(QMouseEvent* e) {
  if (auto* q = d_->events()) {
    const qreal dpr = devicePixelRatioF();
    q->mouseButtonPress(static_cast<float>(e->position().x() * dpr),
                        static_cast<float>(e->position().y() * dpr), osgButton(e->button()));
    update();
  }
}

void OsgWidget::mouseReleaseEvent(QMouseEvent* e) {
  if (auto* q = d_->events()) {
    const qreal dpr = devicePixelRatioF();
    q->mouseButtonRelease(static_cast<float>(e->position().x() * dpr),
                          static_cast<float>(e->position().y() * dpr), osgButton(e->button()));
    update();
  }
}

void OsgWidget::mouseMoveEvent(QMouseEvent* e) {
  if (auto* q = d_->events()) {
    const qreal dpr = devicePixelRatioF();
    q->mouseMotion(static_cast<float>(e->position().x() * dpr),
                   static_cast<float>(e->position().y() * dpr));
    update();
    if (e->buttons() != Qt::NoButton) emit cameraMovedByUser();
  }
}

void OsgWidget::mouseDoubleClickEvent(QMouseEvent* e) {
  home();
  e->accept();
  emit cameraMovedByUser();
}

void OsgWidget::wheelEvent(QWheelEvent* e) {
  if (auto* q = d_->events()) {
    const int dy = e->angleDelta().y();
    if (dy == 0) return;
    q->mouseScroll(dy > 0 ? osgGA::GUIEventAdapter::SCROLL_UP
                          : osgGA::GUIEventAdapter::SCROLL_DOWN);
    update();
    emit cameraMovedByUser();
  }
}

void OsgWidget::keyPressEvent(QKeyEvent* e) {
  const int key = osgKey(e);
  auto* q = d_->events();
  if (key == 0 || !q) {
    QOpenGLWidget::keyPressEvent(e);
    return;
  }
  q->keyPress(key);
  update();
  emit cameraMovedByUser();
}

void OsgWidget::keyReleaseEvent(QKeyEvent* e) {
  const int key = osgKey(e);
  auto* q = d_->events();
  if (key == 0 || !q) {
    QOpenGLWidget::keyReleaseEvent(e);
    return;
  }
  q->keyRelease(key);
  update();
}

}  // namespace rrw::ui
