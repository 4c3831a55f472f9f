#include "view3d/osg_surfaces.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLWidget>
#include <QOpenGLWindow>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <QWidget>

#include "view3d/osg_render_thread.hpp"
#include "view3d/osg_surface_input.hpp"
#include "view3d/osg_viewer_host.hpp"

namespace rrw::ui {
namespace {

constexpr QSize kMinimumSize(160, 120);

int devicePixels(int logical, double dpr) { return std::max(1, qRound(logical * dpr)); }

// ---- Widget: QOpenGLWidget, drawn into Qt's FBO and composited by Qt. ----

class GlWidget final : public ForwardsInput<QOpenGLWidget> {
 public:
  GlWidget(OsgSurface& surface, OsgViewerHost& host, SurfaceHooks hooks, QWidget* parent)
      : ForwardsInput(parent), surface_(surface), host_(host), hooks_(std::move(hooks)) {
    // The keyboard focus is OsgWidget's (it takes it on a click here).
    setFocusPolicy(Qt::NoFocus);
    setMinimumSize(kMinimumSize);
    connect(this, &QOpenGLWidget::frameSwapped, this, [this] {
      if (hooks_.frameSwapped) hooks_.frameSwapped(host_.msSinceFrameStart());
    });
  }
  ~GlWidget() override {
    release();
    disconnect(contextGone_);
  }

  void requestFrame() { update(); }
  double devicePixelRatio() const { return devicePixelRatioF(); }

 protected:
  void initializeGL() override {
    // A floated dock gives a new context and calls this again: start from a clean viewer.
    release();
    disconnect(contextGone_);
    contextGone_ = connect(
        context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] { release(); },
        Qt::DirectConnection);
    host_.createViewer(devicePixels(width(), devicePixelRatioF()),
                       devicePixels(height(), devicePixelRatioF()));
    if (hooks_.resized) hooks_.resized(host_.pixelWidth(), host_.pixelHeight());
  }
  void resizeGL(int, int) override {
    host_.resize(devicePixels(width(), devicePixelRatioF()),
                 devicePixels(height(), devicePixelRatioF()));
    if (hooks_.resized) hooks_.resized(host_.pixelWidth(), host_.pixelHeight());
  }
  // Qt re-creates its framebuffer object on every resize: hand the current one over each frame.
  void paintGL() override { host_.frame(defaultFramebufferObject()); }

 private:
  SurfaceInput input() override { return {surface_, hooks_}; }
  // The viewer releases the scene's GL objects: that needs this widget's context current, and
  // must happen before Qt destroys it.
  void release() {
    if (!host_.hasViewer()) return;
    makeCurrent();
    host_.releaseViewer();
    doneCurrent();
  }

  OsgSurface& surface_;
  OsgViewerHost& host_;
  SurfaceHooks hooks_;
  QMetaObject::Connection contextGone_;
};

class WidgetSurface final : public OsgSurface {
 public:
  WidgetSurface(OsgViewerHost& host, SurfaceHooks hooks, QWidget* parent)
      : host_(host), gl_(new GlWidget(*this, host, std::move(hooks), parent)) {}
  ~WidgetSurface() override { delete gl_; }

  OsgBackend kind() const override { return OsgBackend::Widget; }
  QWidget* widget() override { return gl_; }
  void post(HostJob job) override { job(host_); }
  ViewSnapshot view() const override { return host_.snapshot(); }
  void requestFrame() override { gl_->requestFrame(); }
  // Renders one extra frame into Qt's FBO and reads it back.
  QImage grabFrame() override { return gl_->grabFramebuffer(); }
  double devicePixelRatio() const override { return gl_->devicePixelRatioF(); }
  QSurfaceFormat actualFormat() const override {
    return gl_->context() ? gl_->context()->format() : gl_->format();
  }

 private:
  OsgViewerHost& host_;
  GlWidget* gl_;
};

// ---- Window: QOpenGLWindow in a window container, drawn straight to its window. ----

class GlWindow final : public ForwardsInput<QOpenGLWindow> {
 public:
  GlWindow(OsgSurface& surface, OsgViewerHost& host, SurfaceHooks hooks)
      : ForwardsInput(QOpenGLWindow::NoPartialUpdate),
        surface_(surface),
        host_(host),
        hooks_(std::move(hooks)) {
    setFormat(windowSurfaceFormat());
    // The native window never takes the keyboard focus: keys go to the focus widget (OsgWidget)
    // in the widget tree, so the shortcuts of the view's parents (the main window's F11 and
    // Ctrl+S, the live rig's arrows) work while the view has focus, and the keys the view does not
    // use reach its parents. A focused native child window would hold them (QWindowContainer
    // clears the focus widget when its window is activated).
    setFlag(Qt::WindowDoesNotAcceptFocus);
    connect(this, &QOpenGLWindow::frameSwapped, this, [this] {
      if (hooks_.frameSwapped) hooks_.frameSwapped(host_.msSinceFrameStart());
    });
  }
  ~GlWindow() override {
    release();
    disconnect(contextGone_);
  }

  void requestFrame() { update(); }
  double devicePixelRatio() const { return QOpenGLWindow::devicePixelRatio(); }

  QImage grabFrame() {
    // Not QOpenGLWindow::grabFramebuffer, which reads the back buffer (OsgViewerHost::grabFrame).
    if (!isValid() || !host_.hasViewer()) return {};
    makeCurrent();
    QImage img = host_.grabFrame();
    doneCurrent();
    return img;
  }

 protected:
  // Called once per context; QOpenGLWindow keeps its context when the window is re-parented
  // (a floated dock), so this normally runs once.
  void initializeGL() override {
    release();
    disconnect(contextGone_);
    contextGone_ = connect(
        context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] { release(); },
        Qt::DirectConnection);
    host_.createViewer(devicePixels(width(), devicePixelRatio()),
                       devicePixels(height(), devicePixelRatio()));
    if (hooks_.resized) hooks_.resized(host_.pixelWidth(), host_.pixelHeight());
  }
  void resizeGL(int, int) override {
    host_.resize(devicePixels(width(), devicePixelRatio()),
                 devicePixels(height(), devicePixelRatio()));
    if (hooks_.resized) hooks_.resized(host_.pixelWidth(), host_.pixelHeight());
  }
  // The window's own buffer: its alpha matters only if it has one (a translucent visual).
  void paintGL() override {
    host_.frame(defaultFramebufferObject(), format().alphaBufferSize() > 0);
  }

 private:
  SurfaceInput input() override { return {surface_, hooks_}; }
  void release() {
    if (!host_.hasViewer() || !isValid()) return;
    makeCurrent();
    host_.releaseViewer();
    doneCurrent();
  }

  OsgSurface& surface_;
  OsgViewerHost& host_;
  SurfaceHooks hooks_;
  QMetaObject::Connection contextGone_;
};

class WindowSurface final : public OsgSurface {
 public:
  WindowSurface(OsgViewerHost& host, SurfaceHooks hooks, QWidget* parent)
      : host_(host),
        window_(new GlWindow(*this, host, std::move(hooks))),
        container_(QWidget::createWindowContainer(window_, parent)) {
    // Focus stays with OsgWidget (a focused container would activate the native window).
    container_->setFocusPolicy(Qt::NoFocus);
    container_->setMinimumSize(kMinimumSize);
  }
  // The container owns the window; deleting it closes the window, which releases the viewer.
  ~WindowSurface() override { delete container_; }

  OsgBackend kind() const override { return OsgBackend::Window; }
  QWidget* widget() override { return container_; }
  void post(HostJob job) override { job(host_); }
  ViewSnapshot view() const override { return host_.snapshot(); }
  void requestFrame() override { window_->requestFrame(); }
  QImage grabFrame() override { return window_->grabFrame(); }
  double devicePixelRatio() const override { return window_->devicePixelRatio(); }
  QSurfaceFormat actualFormat() const override {
    return window_->context() ? window_->context()->format() : window_->format();
  }

 private:
  OsgViewerHost& host_;
  GlWindow* window_;
  QWidget* container_;
};

}  // namespace

const char* backendName(OsgBackend backend) {
  switch (backend) {
    case OsgBackend::Threaded: return "render thread";
    case OsgBackend::Window: return "QOpenGLWindow";
    case OsgBackend::Widget: break;
  }
  return "QOpenGLWidget";
}

QSurfaceFormat windowSurfaceFormat() {
  QSurfaceFormat f = QSurfaceFormat::defaultFormat();
  if (f.depthBufferSize() < 24) f.setDepthBufferSize(24);
  if (f.stencilBufferSize() < 8) f.setStencilBufferSize(8);
  return f;
}

std::unique_ptr<OsgSurface> makeOsgSurface(OsgBackend backend, OsgViewerHost& host,
                                           SurfaceHooks hooks, QWidget* parent) {
  switch (backend) {
    case OsgBackend::Threaded:
      if (threadedRenderingSupported()) return makeThreadedSurface(host, std::move(hooks), parent);
      break;
    case OsgBackend::Widget: return std::make_unique<WidgetSurface>(host, std::move(hooks), parent);
    case OsgBackend::Window: break;
  }
  return std::make_unique<WindowSurface>(host, std::move(hooks), parent);
}

}  // namespace rrw::ui
