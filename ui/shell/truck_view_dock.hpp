// Puts the 3D view into the workbench window and keeps it in step with the window: the parameter
// set (geometry), the current run (a snapshot, then live samples while it streams) and the plots'
// time cursor, both ways.
#pragma once

namespace rrw::ui {

class MainWindow;
class TruckView;

// Needs an OpenGL-capable platform (not QT_QPA_PLATFORM=offscreen, where QOpenGLWidget crashes).
TruckView* attachTruckView(MainWindow& window);

}  // namespace rrw::ui
