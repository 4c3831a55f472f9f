add_executable(rollerrig main.cpp)
target_link_libraries(rollerrig PRIVATE rrw_ui rrw_options)
target_compile_definitions(rollerrig PRIVATE RRW_VERSION="${PROJECT_VERSION}")
install(TARGETS rollerrig RUNTIME DESTINATION bin)
