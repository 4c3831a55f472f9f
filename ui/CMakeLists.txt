# rrw_ui: Qt widgets, plots, the 3D view and the worker thread. The only library that sees Qt.
add_library(rrw_ui STATIC
  main_window.cpp main_window.hpp
)
target_include_directories(rrw_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rrw_ui PUBLIC rrw_core Qt6::Widgets PRIVATE rrw_options)
