# The parts of the package made by the built rollerrig-cli from its own option definitions:
#   cmake -DCLI=<rollerrig-cli> -DTEMPLATE=rollerrig-cli.1.in -DMAN=<out .1>
#         -DCOMPLETION=<out bash completion> -P cli_reference.cmake
# The man page is the template with @GENERATED_SECTIONS@ replaced by the option sections.
cmake_minimum_required(VERSION 3.25)
set(ENV{ASAN_OPTIONS} "detect_leaks=0")  # a sanitizer build's CLI runs here too

foreach(what man-sections bash-completion)
  execute_process(COMMAND "${CLI}" --generate-${what} OUTPUT_VARIABLE text RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR text STREQUAL "")
    message(FATAL_ERROR "${CLI} --generate-${what} failed (${rc})")
  endif()
  set(${what} "${text}")
endforeach()

file(READ "${TEMPLATE}" page)
string(FIND "${page}" "@GENERATED_SECTIONS@\n" at)
if(at LESS 0)
  message(FATAL_ERROR "${TEMPLATE}: no @GENERATED_SECTIONS@ line")
endif()
string(REPLACE "@GENERATED_SECTIONS@\n" "${man-sections}" page "${page}")
file(WRITE "${MAN}" "${page}")
file(WRITE "${COMPLETION}" "${bash-completion}")
