# The libFuzzer harnesses of fuzz/ built with the normal compiler and
# fuzz/replay_main.cpp instead of libFuzzer (any compiler; part of the test
# build): they keep building, and ctest fuzz/replay_<harness> replays each
# seed corpus, including the kept findings (regression_*). Fuzzing itself:
# scripts/fuzz.sh (clang, VBELT_FUZZ=ON).
foreach(h units drive case_table gmsh)
  add_executable(fuzz_replay_${h} ${PROJECT_SOURCE_DIR}/fuzz/fuzz_${h}.cpp ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp)
  target_link_libraries(fuzz_replay_${h} PRIVATE vbelt)
  target_compile_definitions(fuzz_replay_${h} PRIVATE VBELT_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  add_test(NAME fuzz/replay_${h} COMMAND fuzz_replay_${h} ${PROJECT_SOURCE_DIR}/fuzz/corpus/${h})
  set_tests_properties(fuzz/replay_${h} PROPERTIES LABELS unit TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "inputs replayed, no finding")
endforeach()
