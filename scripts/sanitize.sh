#!/usr/bin/env bash
# Build vbeltcore with AddressSanitizer + UndefinedBehaviorSanitizer into
# build-asan/ (the project's VBELT_SANITIZE option; gcc) and run the ctest
# suite under them: leaks reported, the first undefined behaviour fatal.
#
#   scripts/sanitize.sh [extra ctest arguments]
#   VBELT_ASAN_SCOPE=unit scripts/sanitize.sh   the unit tests and the CLI
#       tests only (belt_sim, thermal_run and the unit_* executables: about
#       half the build; the verification and regression suites run minutes
#       under the sanitizers)
#
# The Python tests (label python) are left out: they load the module into
# the system's interpreter, which is not built with ASan (the runtime would
# have to be preloaded and reports the interpreter's own allocations).
# Environment: NICE=<n> niceness (default 10), VBELT_ASAN_JOBS=<n> build and
# test jobs (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
NICE=${NICE:-10}
JOBS=${VBELT_ASAN_JOBS:-2}
cmake -S "$ROOT" -B "$ROOT/build-asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVBELT_SANITIZE=ON \
  -DVBELT_BUILD_PYTHON=OFF -DVBELT_BUILD_BENCH=OFF >/dev/null
# install/find_package_consumer is left out too: it links an ordinary
# (uninstrumented) consumer project against the instrumented libvbelt.a,
# which cannot resolve the __asan_/__ubsan_ runtime symbols.
ctest_args=(-LE python -E "^install/")
if [ "${VBELT_ASAN_SCOPE:-all}" = unit ]; then
  targets=(belt_sim thermal_run)
  for d in "$ROOT"/tests/unit/*/; do targets+=("unit_$(basename "$d")"); done
  nice -n "$NICE" cmake --build "$ROOT/build-asan" -j "$JOBS" --target "${targets[@]}"
  ctest_args=(-LE python -E "^install/" -R "^(unit/|cli/)")
else
  nice -n "$NICE" cmake --build "$ROOT/build-asan" -j "$JOBS"
fi
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
nice -n "$NICE" ctest --test-dir "$ROOT/build-asan" -j "$JOBS" "${ctest_args[@]}" --output-on-failure "$@"
