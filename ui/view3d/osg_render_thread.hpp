// The threaded GL surface: a plain QWindow in a window container, drawn by a render thread.
//
// The GUI thread owns the window and its events; the render thread owns the GL context, the OSG
// viewer (the host) and, between frames, the scene. They share no mutable object: the GUI thread
// posts jobs (closures holding values: a pose, a camera, a scene change) and frame requests into
// a mailbox, and the render thread answers with a snapshot of the view and a queued
// "frame swapped" call. The viewer stays single-threaded (OSG's SingleThreaded model): the one
// thread that draws is simply not the GUI thread.
//
// Why: under Mesa's llvmpipe a frame's draw and swap take 10-20 ms of wall time, during which a
// GUI-thread surface runs no timer, no plot and no input (docs/performance.md).
#pragma once

#include <memory>

#include "view3d/osg_surfaces.hpp"

class QWidget;

namespace rrw::ui {

// Whether the platform can make a context current on a window from a thread other than the GUI
// thread (QOpenGLContext::supportsThreadedOpenGL; xcb with GLX can, some drivers cannot).
bool threadedRenderingSupported();

std::unique_ptr<OsgSurface> makeThreadedSurface(OsgViewerHost& host, SurfaceHooks hooks,
                                                QWidget* parent);

}  // namespace rrw::ui
