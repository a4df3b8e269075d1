#!/usr/bin/env bash
# Builds the libFuzzer harnesses in fuzz/ with clang and runs each for a bounded time.
#   scripts/fuzz.sh [SECONDS_PER_FUZZER]   (default 60; CI uses the default)
# Seeds come from data/ and small hand-made inputs; new findings are kept in build-fuzz/corpus-*
# and any crash input in build-fuzz/crash-* (turn those into regression tests).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="${ZIPIT_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${1:-60}"

ZIPIT_WITH_FUZZ=1 "$root/scripts/install-deps.sh"
start=$(date +%s)
cmake -S "$root/fuzz" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build "$build" -j "$(nproc)"
built=$(date +%s)
echo "fuzz: build $((built - start)) s"

seed() { # name, then files
  local dir="$build/corpus-$1"; shift
  mkdir -p "$dir"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$dir/" || true; done
}
mkdir -p "$build/seeds"
printf '\x0cOFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > "$build/seeds/tet.off"
printf '\x01v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$build/seeds/tri.obj"
printf '\x0a# labels\n0 0 1 1 -1 2 2 0 1 2\n' > "$build/seeds/ten.labels"
printf 'make\0mesh.off\0--labels\0l.txt\0--bed\0600x400\0--order\0 0,1,2\0--windings\x002,3.5,1' > "$build/seeds/make.args"
seed mesh "$build/seeds/tet.off" "$build/seeds/tri.obj"
seed labels "$build/seeds/ten.labels"
seed cli "$build/seeds/make.args"

cd "$build"
for f in labels mesh cli; do
  bin="fuzz_$f"
  [ "$f" = cli ] && bin=fuzz_cli_options
  t0=$(date +%s)
  "./$bin" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 "corpus-$f" \
    > "log-$f.txt" 2>&1 || { tail -30 "log-$f.txt"; echo "fuzz: $bin FAILED"; exit 1; }
  echo "fuzz: $bin ran $(( $(date +%s) - t0 )) s, $(grep -o 'stat::number_of_executed_units: [0-9]*' "log-$f.txt" || tail -1 "log-$f.txt" | cut -c1-80)"
done
