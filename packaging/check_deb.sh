#!/usr/bin/env bash
# dpkg -x a noodlepan .deb into a fresh root and run what it holds from there; the programs
# link the system's libraries, so the library path stays as it is.
#   check_deb.sh PACKAGE.deb
set -euo pipefail
deb=$(realpath "$1")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "check_deb: $(basename "$deb"): $*" >&2; exit 1; }

dpkg-deb -I "$deb" > "$tmp/info"
grep -q '^ Depends: .*lib' "$tmp/info" || { cat "$tmp/info"; fail "no shlibdeps Depends line"; }
grep '^ Depends:' "$tmp/info"

start=$EPOCHREALTIME
dpkg -x "$deb" "$tmp/root"
usr=$tmp/root/usr
share=$usr/share/noodlepan
mkdir "$tmp/run" && cd "$tmp/run"
if [ -x "$usr/bin/player" ]; then
  [ -f "$usr/share/doc/noodlepan/kiosk.md" ] || fail "the player package lacks docs/kiosk.md"
  EGL_PLATFORM=surfaceless "$usr/bin/player" --headless --frames 1 --size 64x64 -q \
    --input "replay:$share/traces/idle.trace" --out first > player.log 2>&1 || {
    cat player.log; fail "extracted player failed"; }
  [ -f "$(find first -name '*.png' | head -1)" ] || fail "extracted player wrote no frame"
  echo "check_deb: $(basename "$deb"): dpkg -x to first frame $(awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.2f", b - a }') s"
fi
if [ -x "$usr/bin/bake" ]; then
  for scene in "$share"/configs/*.yaml "$share"/configs/motion/*.yaml; do
    case $scene in */kiosk.yaml) continue ;; esac
    "$usr/bin/bake" validate -q "$scene" || fail "extracted bake validate $scene failed"
  done
  "$usr/bin/bake" --version | grep -q '^bake ' || fail "extracted bake --version"
  "$usr/bin/bake" run -q --progress none "$share/configs/paper.yaml" -o baked > bake.log 2>&1 || {
    cat bake.log; fail "extracted bake run of paper.yaml failed"; }
  for f in baked/clip.h5 baked/atlas/atlas.json baked/preview.mp4; do
    [ -s "$f" ] || fail "extracted bake run wrote no $f"
  done
fi
echo "check_deb: $(basename "$deb"): ok"
