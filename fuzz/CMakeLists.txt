# libFuzzer harnesses of the input parsers (VBELT_FUZZ=ON, clang only; see
# scripts/fuzz.sh). The whole library is then compiled with
# -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt); the
# harnesses link the fuzzer's main. Seed corpora: fuzz/corpus/<harness>/.
# ctest runs each harness briefly (VBELT_FUZZ_RUNS inputs beyond its seeds,
# label fuzz); long runs: scripts/fuzz.sh [seconds].
set(VBELT_FUZZ_RUNS 2000 CACHE STRING "inputs per harness in the ctest fuzz runs")
foreach(h units drive case_table gmsh)
  add_executable(fuzz_${h} fuzz_${h}.cpp)
  target_link_libraries(fuzz_${h} PRIVATE vbelt)
  target_compile_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${h} PRIVATE VBELT_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  # New inputs go to the first directory (in the build tree); the checked-in
  # seeds are only read.
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus/${h})
  add_test(NAME fuzz/${h}
           COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
                   UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
                   $<TARGET_FILE:fuzz_${h}> -runs=${VBELT_FUZZ_RUNS} -max_len=4096 -timeout=30
                   -rss_limit_mb=4096 ${CMAKE_CURRENT_BINARY_DIR}/corpus/${h}
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h})
  set_tests_properties(fuzz/${h} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
