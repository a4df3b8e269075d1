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
# Two shards side by side (CI has two cores and the sanitized tests are single-threaded): the
# test names, alternately, go to two files that Catch2 reads with -f (a comma in a name must be
# escaped there, or Catch2 splits the name into two specs).
# Catch2 v2 exits with the number of tests it listed, so listing is never taken as a failure here;
# the count check below is what catches a listing that went wrong.
list_tests() { "$build/tests/zipit_tests" --list-test-names-only "$@" || true; }
list_tests "~[slow]" | sed -e '/^$/d' -e 's/,/\\,/g' > "$build/tests.all"
[ -s "$build/tests.all" ] || { echo "sanitizers: zipit_tests listed no tests"; exit 1; }
awk 'NR % 2 == 1' "$build/tests.all" > "$build/tests.shard0"
awk 'NR % 2 == 0' "$build/tests.all" > "$build/tests.shard1"
listed=0
for shard in 0 1; do  # every name must match in its shard, or a test would silently not run
  listed=$(( listed + $(list_tests -f "$build/tests.shard$shard" | sed '/^$/d' | wc -l) ))
done
[ "$listed" = "$(wc -l < "$build/tests.all")" ] || { echo "sanitizers: the shards list $listed tests, not $(wc -l < "$build/tests.all")"; exit 1; }
pids=()
for shard in 0 1; do
  "$build/tests/zipit_tests" -f "$build/tests.shard$shard" > "$build/tests.shard$shard.log" 2>&1 &
  pids+=($!)
done
failed=0
for shard in 0 1; do
  if ! wait "${pids[$shard]}"; then
    cat "$build/tests.shard$shard.log"; echo "sanitizers: shard $shard FAILED"; failed=1
  else
    tail -3 "$build/tests.shard$shard.log"
  fi
done
[ "$failed" = 0 ] || exit 1
echo "sanitizers: build $((built - start)) s, tests $(( $(date +%s) - built )) s"
