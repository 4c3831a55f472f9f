# rrw_ui: Qt widgets, plots and the run worker. The only library that sees Qt; the only files
# that include qcustomplot.h are in plot/ (a translation unit including it costs ~17 s).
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
  locus_view.cpp locus_view.hpp
  whatif_panel.cpp whatif_panel.hpp
  responsiveness_bench.cpp responsiveness_bench.hpp
  plot/time_history_plot.cpp plot/time_history_plot.hpp
  plot/root_locus_plot.cpp plot/root_locus_plot.hpp
  plot/plot_palette.cpp plot/plot_palette.hpp
)
target_include_directories(rrw_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rrw_ui
  PUBLIC rrw_core Qt6::Widgets
  PRIVATE Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6 rrw_options)
