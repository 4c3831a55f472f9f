# rrw_core: the Qt-free library (parameters, models, solvers, fits, file formats).
add_library(rrw_core STATIC
  src/units.cpp
  src/parameters.cpp
  src/presets.cpp
  src/parameter_file.cpp
  src/linear_model.cpp
  src/modal_analysis.cpp
  src/linear_response.cpp
  src/time_history_csv.cpp
  src/thesis_tables.cpp
  src/conical_geometry.cpp
  src/nonlinear_forces.cpp
  src/bearing_friction.cpp
  src/nonlinear_model.cpp
  src/nonlinear_simulation.cpp
  src/decay_fit.cpp
  src/nonlinear_setup.cpp
  src/hunting_analysis.cpp
  src/nonlinear_csv.cpp
)
find_package(Threads REQUIRED)
target_include_directories(rrw_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rrw_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE nlohmann_json::nlohmann_json
                      PUBLIC $<BUILD_INTERFACE:rrw_options>)
