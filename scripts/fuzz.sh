#!/usr/bin/env bash
# Build the libFuzzer harnesses of fuzz/ with clang into build-fuzz/ and run
# each one for SECONDS (default 60) on a working corpus in
# build-fuzz/fuzz/corpus/<harness>/ seeded from fuzz/corpus/<harness>/.
#
#   scripts/fuzz.sh [seconds] [harness...]     (harnesses: units drive case_table gmsh)
#
# A finding (a crash, an exception other than vbelt::Error, a sanitizer
# report, a timeout) stops that harness and leaves the input as
# build-fuzz/fuzz/<harness>-crash-* (or -timeout-, -oom-); the script then
# exits non-zero. Installs clang and libomp-dev (Debian) when missing.
# Environment: VBELT_FUZZ_JOBS=<n> build jobs (default 2), NICE=<n> niceness
# of the build and the runs (default 10).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
SECONDS_PER=${1:-60}
shift || true
HARNESSES=("$@")
[ ${#HARNESSES[@]} -eq 0 ] && HARNESSES=(units drive case_table gmsh)
NICE=${NICE:-10}
# clang, and its OpenMP runtime (SuiteSparse's and SUNDIALS' CMake packages ask for OpenMP).
missing=()
for p in clang libomp-dev; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  echo "fuzz.sh: installing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S "$ROOT" -B "$ROOT/build-fuzz" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DVBELT_FUZZ=ON \
  -DVBELT_BUILD_TESTS=OFF -DVBELT_BUILD_PYTHON=OFF -DVBELT_BUILD_BENCH=OFF -DVBELT_BUILD_APPS=OFF >/dev/null
targets=()
for h in "${HARNESSES[@]}"; do targets+=("fuzz_$h"); done
nice -n "$NICE" cmake --build "$ROOT/build-fuzz" -j "${VBELT_FUZZ_JOBS:-2}" --target "${targets[@]}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
status=0
for h in "${HARNESSES[@]}"; do
  work="$ROOT/build-fuzz/fuzz/corpus/$h"
  mkdir -p "$work"
  echo "== fuzz_$h: ${SECONDS_PER} s"
  ( cd "$ROOT/build-fuzz/fuzz" &&
    nice -n "$NICE" ./fuzz_$h -max_total_time="$SECONDS_PER" -max_len=4096 -timeout=30 -rss_limit_mb=4096 \
      -artifact_prefix="$h-" -print_final_stats=1 "$work" "$ROOT/fuzz/corpus/$h" ) || { status=1; echo "== fuzz_$h: FINDING"; }
done
exit $status
