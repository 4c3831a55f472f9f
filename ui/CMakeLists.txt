# rrw_ui: Qt widgets, plots, the 3D view and the run worker. The only library that sees Qt; the
# only files that include qcustomplot.h are in plot/ (a translation unit including it costs
# ~17 s), and the only files that include OpenSceneGraph are in view3d/.
add_library(rrw_ui STATIC
  main_window.cpp main_window.hpp
  app_settings.cpp app_settings.hpp
  unit_text.cpp unit_text.hpp
  parameter_document.cpp parameter_document.hpp
  parameter_editor.cpp parameter_editor.hpp
  parameter_diff.cpp parameter_diff.hpp
  compare_dialog.cpp compare_dialog.hpp
  autosave_store.cpp autosave_store.hpp
  run_request.cpp run_request.hpp
  staging_buffer.cpp staging_buffer.hpp
  run_worker.cpp run_worker.hpp
  run_store.cpp run_store.hpp
  run_controller.cpp run_controller.hpp
  run_panel.cpp run_panel.hpp
  run_list_widget.cpp run_list_widget.hpp
  run_export.cpp run_export.hpp
  startup_run.cpp startup_run.hpp
  wheel_sample.cpp wheel_sample.hpp
  wheel_panels_link.cpp wheel_panels_link.hpp
  plot_split.cpp plot_split.hpp
  locus_view.cpp locus_view.hpp
  whatif_panel.cpp whatif_panel.hpp
  responsiveness_bench.cpp responsiveness_bench.hpp
  frame_rate_bench.cpp frame_rate_bench.hpp
  cpu_usage.cpp cpu_usage.hpp
  # The live rig: the worker thread, the panel, the guided demo, its window.
  live_rig_worker.cpp live_rig_worker.hpp
  live_rig_panel.cpp live_rig_panel.hpp
  live_demo.cpp live_demo.hpp
  live_rig_window.cpp live_rig_window.hpp
  plot/live_scroll_plot.cpp plot/live_scroll_plot.hpp
  plot/time_history_plot.cpp plot/time_history_plot.hpp
  plot/root_locus_plot.cpp plot/root_locus_plot.hpp
  plot/panel_rows.cpp plot/panel_rows.hpp
  plot/legend_fit.cpp plot/legend_fit.hpp
  plot/shared_time_axis.cpp plot/shared_time_axis.hpp
  plot/plot_canvas.cpp plot/plot_canvas.hpp
  plot/plot_palette.cpp plot/plot_palette.hpp
  plot/wheel_history_plot.cpp plot/wheel_history_plot.hpp
  plot/min_max_envelope.hpp
  # Recordings (issue 6): import in a worker, the overlay, the residual panel, the fit points.
  background_jobs.cpp background_jobs.hpp
  recording_loader.cpp recording_loader.hpp
  recording_import_dialog.cpp recording_import_dialog.hpp
  recording_preview.cpp recording_preview.hpp
  import_mapping_editor.cpp import_mapping_editor.hpp
  import_profiles.cpp import_profiles.hpp
  plot/recording_preview_plot.cpp plot/recording_preview_plot.hpp
  recording_store.cpp recording_store.hpp
  recordings_panel.cpp recordings_panel.hpp
  recording_comparison.hpp history_columns.hpp colour_swatch.cpp colour_swatch.hpp
  recording_align_tools.cpp recording_align_tools.hpp
  recording_fit_tab.cpp recording_fit_tab.hpp
  fit_table.cpp fit_table.hpp
  plot/recording_overlay.cpp plot/recording_overlay.hpp
  plot/fit_curves.cpp plot/fit_curves.hpp
  plot/residual_plot.cpp plot/residual_plot.hpp
  plot/recording_fit_points.cpp plot/recording_fit_points.hpp
  # The 3D view: osg_widget is the one Qt/OSG adapter (over a viewer host and two GL surfaces);
  # the scene files build the OSG graph.
  view3d/osg_widget.cpp view3d/osg_widget.hpp
  view3d/osg_viewer_host.cpp view3d/osg_viewer_host.hpp
  view3d/osg_surfaces.cpp view3d/osg_surfaces.hpp
  view3d/osg_surface_input.cpp view3d/osg_surface_input.hpp
  view3d/osg_render_thread.cpp view3d/osg_render_thread.hpp
  view3d/frame_recorder.cpp view3d/frame_recorder.hpp
  view3d/nonlinear_indicators.cpp view3d/nonlinear_indicators.hpp
  view3d/scene_shapes.cpp view3d/scene_shapes.hpp
  view3d/truck_bodies.cpp view3d/truck_bodies.hpp
  view3d/hud_painter.cpp view3d/hud_painter.hpp
  view3d/truck_hud.cpp view3d/truck_hud.hpp
  view3d/truck_scene.cpp view3d/truck_scene.hpp
  view3d/truck_view.cpp view3d/truck_view.hpp
  view3d/truck_view_dock.cpp view3d/truck_view_dock.hpp
)
target_include_directories(rrw_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# OSG's headers are not warning-clean under the project's flags; none of the public headers
# include them, so SYSTEM stays private.
target_include_directories(rrw_ui SYSTEM PRIVATE ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(rrw_ui
  PUBLIC rrw_core Qt6::Widgets Qt6::OpenGLWidgets
  PRIVATE Qt6::OpenGL Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6
          ${OPENSCENEGRAPH_LIBRARIES} rrw_options)
