#!/usr/bin/env bash
# The main job on the bundled default model: builds the zipit program and runs `zipit make` on
# the paper's T shape in data/ (with its three-cylinder labelling), writing the cut plans and
# everything else into zipit-out/ (or the folder given as the first argument).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="${ZIPIT_BUILD_DIR:-$root/build}"
out="${1:-zipit-out}"

"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target zipit_cli -j "$(nproc)"

"$build/bin/zipit" make "$root/data/t_shape.off" --labels "$root/data/t_shape.labels" --out "$out"
echo "zipit: the laser-cut plans are $out/sheet-NN.svg (and .dxf, plans.pdf to print); open"
echo "       $out/viewer.html in a browser to turn the zipped ribbon, find a piece and watch it zip up;"
echo "       $out/sewing.svg is the order of assembly and $out/report.json has every figure"
