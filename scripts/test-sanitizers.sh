#!/usr/bin/env bash
# Builds the tests with AddressSanitizer and UndefinedBehaviorSanitizer and runs all of them but
# the [slow] ones (the CGAL-mesh sweep of auto_decompose for k = 2..8, which the plain build runs).
#   ZIPIT_ASAN_BUILD_DIR  build folder (default: build-asan)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="${ZIPIT_ASAN_BUILD_DIR:-$root/build-asan}"

"$root/scripts/install-deps.sh"
"$root/scripts/fetch-test-data.sh" --optional >/dev/null

start=$(date +%s)
# -O1 -g1: sanitizer builds of CGAL-heavy code are the longest part of CI; line tables are
# enough for readable reports.
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
      -DZIPIT_SANITIZE=ON \
      -DZIPIT_BUILD_BENCHMARKS=OFF -DZIPIT_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "$build" --target zipit_tests zipit_cli -j "$(nproc)"
built=$(date +%s)

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS=suppressions=$root/tests/leaks.supp:print_suppressions=0 # inherited by the zipit runs of the CLI tests
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:suppressions=$root/tests/sanitizers.supp
export ZIPIT_DATA_DIR="${ZIPIT_DATA_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/zipit/cgal-meshes}"
"$build/tests/zipit_tests" "~[slow]"
echo "sanitizers: build $((built - start)) s, tests $(( $(date +%s) - built )) s"
