find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(rrw_core_tests
  core/test_units_parameters.cpp
  core/test_parameter_file.cpp
  core/test_linear_model.cpp
  core/test_thesis_linear_tables.cpp
  core/test_decay_fit.cpp
  core/test_recording_readers.cpp
  core/test_recording_raw.cpp
  core/test_nonlinear_model.cpp
  core/test_nonlinear_simulation.cpp
  core/test_hunting_analysis.cpp
  core/test_fast_trig.cpp
  core/test_table8_nonlinear.cpp
  core/test_contact_table.cpp
  core/test_contact_mechanics.cpp
  core/test_contact_tabulated_creep.cpp
  core/test_truck_kinematics.cpp
  core/test_history_interpolation.cpp
  core/test_chunked_history.cpp
  core/test_live_simulation.cpp
  core/test_recording_alignment.cpp
)
target_link_libraries(rrw_core_tests PRIVATE rrw_core GTest::gtest_main rrw_options)
gtest_discover_tests(rrw_core_tests DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1")

# The CLI as scripts use it: run the real binary, parse its JSON and CSV.
add_executable(rrw_cli_tests cli/cli_runner.cpp cli/test_cli.cpp cli/test_cli_recordings.cpp)
target_link_libraries(rrw_cli_tests PRIVATE rrw_core GTest::gtest_main nlohmann_json::nlohmann_json
                      rrw_options)
target_compile_definitions(rrw_cli_tests PRIVATE RRW_CLI_PATH="$<TARGET_FILE:rollerrig-cli>"
                           RRW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           RRW_MAN_PAGE="${CMAKE_BINARY_DIR}/packaging/man/rollerrig-cli.1"
                           RRW_BASH_COMPLETION="${CMAKE_BINARY_DIR}/packaging/bash-completion/rollerrig-cli")
# The man page and the completion script the build generates (packaging/CMakeLists.txt).
add_dependencies(rrw_cli_tests rollerrig-cli cli_reference)
gtest_discover_tests(rrw_cli_tests DISCOVERY_MODE PRE_TEST)

if(RRW_BUILD_GUI)
  add_subdirectory(ui)
endif()

# The user guide: links, pictures and the screenshot commands it shows agree with the tree.
add_test(NAME docs_current
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_docs_current.sh ${PROJECT_SOURCE_DIR})

# The Debian package: build it, check it (lintian), unpack it and run what it installed with the
# source and build trees hidden. An optimised build without sanitizers is held to the release
# checks too (lintian's warnings, no source path in the binaries). 77: no mount namespace here.
if(RRW_BUILD_GUI)
  set(rrw_package_checks "")
  if(NOT RRW_SANITIZE AND NOT RRW_FUZZ AND RRW_HARDEN AND CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo|MinSizeRel)$")
    set(rrw_package_checks release)
  endif()
  add_test(NAME deb_package
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/test_deb_package.sh ${CMAKE_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${rrw_package_checks})
  set_tests_properties(deb_package PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endif()
