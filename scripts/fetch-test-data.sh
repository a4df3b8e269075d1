#!/usr/bin/env bash
# Fetches the real meshes the tests use from Debian's libcgal-demo package (downloaded, never
# installed) and caches data/meshes/*.off outside the source tree. Prints the cache folder.
#   --optional      exit 0 (with a message) when the package cannot be had
#   ZIPIT_DATA_DIR  where the meshes go (default: ~/.cache/zipit/cgal-meshes)
set -euo pipefail
optional=0
[[ "${1:-}" == --optional ]] && optional=1
fail() { echo "zipit: $*" >&2; if ((optional)); then echo "zipit: tests that need the CGAL meshes will be skipped" >&2; exit 0; fi; exit 1; }

dest="${ZIPIT_DATA_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/zipit/cgal-meshes}"
stamp="$dest/.complete"
if [[ -f "$stamp" ]]; then echo "$dest"; exit 0; fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
chmod 777 "$work"   # apt's _apt user writes the download here

download() { apt-get download libcgal-demo >/dev/null 2>&1; }
if ! download; then
  # On a fresh machine the package lists are empty or stale.
  if [[ $(id -u) -eq 0 ]]; then apt-get update -qq >/dev/null || true; else sudo apt-get update -qq >/dev/null || true; fi
  download || fail "cannot download Debian package libcgal-demo"
fi

deb=$(ls libcgal-demo_*.deb)
dpkg-deb --fsys-tarfile "$deb" | tar -x --wildcards '*/data.tar.gz'
archive=$(find . -name data.tar.gz | head -n 1)
[[ -n "$archive" ]] || fail "$deb holds no data.tar.gz"

mkdir -p "$dest.partial"
tar -xzf "$archive" -C "$dest.partial" --wildcards 'data/meshes/*.off'
rm -rf "$dest"
mkdir -p "$(dirname "$dest")"
mv "$dest.partial/data/meshes" "$dest"
rm -rf "$dest.partial"
echo "libcgal-demo ${deb#libcgal-demo_}" > "$stamp"
echo "$dest"
