# ui/live: the live rig's panel (its own 3D view and scrolling plots) and the guided demo.
rrw_ui_library(rrw_ui_live
  live_demo.cpp
  live_demo.hpp
  live_rig_panel.cpp
  live_rig_panel.hpp
)
target_link_libraries(rrw_ui_live PUBLIC rrw_ui_model rrw_ui_plot rrw_ui_view3d Qt6::Widgets)
