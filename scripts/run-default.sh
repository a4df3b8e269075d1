#!/usr/bin/env bash
# The main job on the bundled default model: builds the zipit program and runs it on the paper's
# T shape in data/ (with its three-cylinder labelling), writing the outputs to zipit-out/ (or the
# folder given as the first argument).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="${ZIPIT_BUILD_DIR:-$root/build}"
out="${1:-zipit-out}"

"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target zipit_cli -j "$(nproc)"

"$build/bin/zipit" param "$root/data/t_shape.off" --labels "$root/data/t_shape.labels" --out "$out"
echo "zipit: open $out/param.svg to see the flattened cylinders; $out/report.json has the figures"
