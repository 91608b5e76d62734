#!/usr/bin/env bash
# cmake --install into a temporary prefix, then run the installed player and bake from
# elsewhere, so that a path into the source or build tree would show up as a failure.
#   test_install.sh BUILD_DIR
set -euo pipefail
build=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "test_install: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" > "$tmp/install.log"
share=$prefix/share/noodlepan
for f in bin/bake bin/player share/noodlepan/set/set.json share/noodlepan/atlas/atlas.json \
         share/noodlepan/traces/idle.trace share/noodlepan/configs/kiosk.yaml \
         share/noodlepan/configs/sets/default.yaml share/doc/noodlepan/README.md \
         share/doc/noodlepan/scene.md share/man/man1/bake.1 share/man/man1/player.1 \
         lib/systemd/system/noodlepan-player.service; do
  [ -e "$prefix/$f" ] || fail "missing $f"
done
[ -z "$(find "$prefix" -name '*.py' -o -name '*bench*' -o -path '*fixtures*')" ] || fail "test or bench files installed"

# A working directory holding no data/ or configs/, so relative lookups would fail.
mkdir "$tmp/elsewhere" && cd "$tmp/elsewhere"
unset NP_DATA_DIR
"$prefix/bin/player" --headless --frames 5 --size 64x64 --input "replay:$share/traces/idle.trace" \
  --out frames > player.log 2>&1 || { cat player.log; fail "installed player failed"; }
n=$(find frames -name '*.png' | wc -l)
[ "$n" -eq 5 ] || { cat player.log; fail "installed player wrote $n frames, not 5"; }
"$prefix/bin/player" --headless --frames 1 --size 64x64 --input "replay:$share/traces/idle.trace" \
  --config "$share/configs/kiosk.yaml" -q || fail "installed player rejects the installed kiosk.yaml"

# Headless runs skip the attract trace, so check that the example config's path resolves.
attract=$(sed -n 's/^ *attract_trace: *\([^ #]*\).*/\1/p' "$share/configs/kiosk.yaml")
[ -f "$share/configs/$attract" ] || fail "kiosk.yaml's attract_trace $attract is not installed"

for scene in "$share"/configs/*.yaml "$share"/configs/motion/*.yaml; do
  case $scene in */kiosk.yaml) continue ;; esac
  "$prefix/bin/bake" validate -q "$scene" || fail "installed bake validate $scene failed"
done
# With its share directory gone the installed player must fail naming it, not fall back to the
# source tree it was built from.
mv "$share" "$share.away"
if "$prefix/bin/player" --headless --frames 1 --size 64x64 -q > nodata.log 2>&1; then
  fail "installed player ran with its share directory gone (it read data from elsewhere)"
fi
grep -q "$share" nodata.log || { cat nodata.log; fail "the player's error does not name $share"; }
mv "$share.away" "$share"

"$prefix/bin/bake" info "$share/set" > info.log || fail "installed bake info failed"
grep -q "5 clips" info.log || { cat info.log; fail "bake info does not see the installed set"; }
"$prefix/bin/bake" --version | grep -q "^bake " || fail "bake --version"
echo "test_install: ok ($n frames; prefix $(du -sh "$prefix" | cut -f1))"
