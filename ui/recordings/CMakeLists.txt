# ui/recordings: the import dialog and its column mapping, the Recordings dock with its fit and
# alignment tabs, the fit table.
rrw_ui_library(rrw_ui_recordings
  fit_table.cpp
  fit_table.hpp
  import_mapping_editor.cpp
  import_mapping_editor.hpp
  recording_align_tools.cpp
  recording_align_tools.hpp
  recording_fit_tab.cpp
  recording_fit_tab.hpp
  recording_import_dialog.cpp
  recording_import_dialog.hpp
  recordings_panel.cpp
  recordings_panel.hpp
)
target_link_libraries(rrw_ui_recordings PUBLIC rrw_ui_model rrw_ui_plot Qt6::Widgets)
