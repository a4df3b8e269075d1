#!/usr/bin/env bash
# Installs what is missing, builds zipit with its tests, fetches the test meshes and runs ctest.
#   ZIPIT_BUILD_DIR  build folder (default: build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="${ZIPIT_BUILD_DIR:-$root/build}"

"$root/scripts/install-deps.sh"
"$root/scripts/fetch-test-data.sh" --optional >/dev/null

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DZIPIT_BUILD_TESTS=ON ${ZIPIT_CMAKE_ARGS:-}
cmake --build "$build" -j "$(nproc)"
ctest --test-dir "$build" -j "$(nproc)" --output-on-failure
