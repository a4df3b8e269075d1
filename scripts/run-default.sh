#!/usr/bin/env bash
# The main job on the bundled default model: builds the zipit program and runs it on the T shape
# in data/, writing its outputs to zipit-out/ (or the folder given as the first argument).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="${ZIPIT_BUILD_DIR:-$root/build}"
out="${1:-zipit-out}"

"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target zipit_cli -j "$(nproc)"

mkdir -p "$out"
"$build/bin/zipit" info "$root/data/t_shape.off"
"$build/bin/zipit" info "$root/data/t_shape.off" --json > "$out/info.json"
echo "zipit: wrote $out/info.json"
