# rrw_ui: Qt widgets, plots, the 3D view and the worker thread. The only library that sees Qt.
add_library(rrw_ui STATIC
  main_window.cpp main_window.hpp
  # The 3D view: osg_widget is the one Qt/OSG adapter; the scene files build the OSG graph.
  view3d/osg_widget.cpp view3d/osg_widget.hpp
  view3d/scene_shapes.cpp view3d/scene_shapes.hpp
  view3d/truck_bodies.cpp view3d/truck_bodies.hpp
  view3d/truck_hud.cpp view3d/truck_hud.hpp
  view3d/truck_scene.cpp view3d/truck_scene.hpp
  view3d/truck_view.cpp view3d/truck_view.hpp
)
target_include_directories(rrw_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# OSG's headers are not warning-clean under the project's flags; none of the public headers
# include them, so SYSTEM stays private.
target_include_directories(rrw_ui SYSTEM PRIVATE ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(rrw_ui PUBLIC rrw_core Qt6::Widgets Qt6::OpenGLWidgets
                      PRIVATE Qt6::OpenGL ${OPENSCENEGRAPH_LIBRARIES} rrw_options)
