# rollerrig-view3d: the 3D view on its own, for classroom demos, screenshots and the frame-rate
# measurement (not installed with the workbench's main programs' tests; see --help).
add_executable(rollerrig-view3d main.cpp)
target_link_libraries(rollerrig-view3d PRIVATE rrw_ui rrw_options)
install(TARGETS rollerrig-view3d RUNTIME DESTINATION bin)
target_compile_definitions(rollerrig-view3d PRIVATE RRW_VERSION="${PROJECT_VERSION}")
