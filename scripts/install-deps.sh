#!/usr/bin/env bash
# Installs the Debian packages zipit needs to build and test, but only those that are missing,
# so a second run costs a dpkg query and nothing else. Used by both README commands and by CI.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev      # linear algebra (required)
  libcgal-dev        # half-edge mesh, IO, geodesics, CDT (required, header-only)
  libgmp-dev libmpfr-dev libboost-dev  # CGAL's own dependencies
  catch2             # unit tests (Catch2 v2)
  libcli11-dev       # command-line parsing for the zipit program
  nlohmann-json3-dev # report.json writer
  libsuitesparse-dev # optional CHOLMOD solver (faster sparse Cholesky)
  libopenblas0-serial # single-threaded optimized BLAS for CHOLMOD supernodal factorization
  python3-ezdxf      # tests read the DXF cut plans back with an independent DXF library
  libcairo2-dev      # plans.pdf (zipit::pdf; optional: without it zipit builds and writes no PDF)
  fonts-dejavu-core  # the font plans.pdf's text is set in (cairo finds it through fontconfig)
  poppler-utils      # tests read plans.pdf back (pdfinfo, pdftoppm)
  chromium           # the viewer_browser test opens viewer.html in headless Chromium (WebGL by SwiftShader)
)
if [[ "${ZIPIT_WITH_FUZZ:-0}" == 1 ]]; then packages+=(clang libclang-rt-dev); fi
# bench_nesting measures libnest2d's nester against zipit's on the same pieces (optional: without
# these it measures zipit's alone); libnest2d's headers need Clipper and NLopt.
if [[ "${ZIPIT_WITH_LIBNEST2D:-0}" == 1 ]]; then packages+=(libnest2d-dev libpolyclipping-dev libnlopt-cxx-dev); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]} == 0)); then exit 0; fi

echo "zipit: installing missing packages: ${missing[*]}" >&2
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
# A fresh machine has empty or stale package lists: update before installing.
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
