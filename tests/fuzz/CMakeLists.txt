# libFuzzer targets (RRW_FUZZ=ON, clang only). Not part of ctest or CI; see "Fuzzing" in
# docs/recordings.md.
add_executable(fuzz_recording_reader fuzz_recording_reader.cpp)
target_link_libraries(fuzz_recording_reader PRIVATE rrw_core rrw_options)
target_link_options(fuzz_recording_reader PRIVATE -fsanitize=fuzzer)
