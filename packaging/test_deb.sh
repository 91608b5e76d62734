#!/usr/bin/env bash
# Builds the .deb packages (single and split) from a configured build tree into a temporary
# directory and checks each one from a fresh root (check_deb.sh), then removes them.
#   test_deb.sh BUILD_DIR
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=$(realpath "$1")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cd "$build"
"${CPACK:-cpack}" -G DEB -B "$tmp/single" > "$tmp/cpack.log" 2>&1 || { cat "$tmp/cpack.log"; exit 1; }
"${CPACK:-cpack}" -G DEB -B "$tmp/split" -D CPACK_DEB_COMPONENT_INSTALL=ON >> "$tmp/cpack.log" 2>&1 || {
  cat "$tmp/cpack.log"; exit 1; }
debs=("$tmp"/single/noodlepan*.deb "$tmp"/split/noodlepan*.deb)
[ "${#debs[@]}" -eq 3 ] || { ls -R "$tmp"; echo "test_deb: expected 3 packages, got ${#debs[@]}" >&2; exit 1; }
for deb in "${debs[@]}"; do
  echo "test_deb: $(basename "$deb") $(du -h "$deb" | cut -f1)"
  bash "$here/check_deb.sh" "$deb"
done
