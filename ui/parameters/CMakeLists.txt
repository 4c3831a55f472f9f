# ui/parameters: the parameter editor, the compare dialog and the what-if sliders.
rrw_ui_library(rrw_ui_parameters
  compare_dialog.cpp
  compare_dialog.hpp
  parameter_editor.cpp
  parameter_editor.hpp
  whatif_panel.cpp
  whatif_panel.hpp
)
target_link_libraries(rrw_ui_parameters PUBLIC rrw_ui_model Qt6::Widgets)
