#!/usr/bin/env bash
# Opens a replay.html in headless Chromium from its file URL and checks that the scene was
# drawn: the page's test hooks on <body> say it rendered, how many bodies it drew, and how many
# canvas pixels differ from the background, and how many shapes it drew from stored triangle
# meshes. Saves a screenshot as replay.png beside the page.
#   check_replay.sh <replay.html> <expected number of bodies> [min non-background pixels] [min mesh shapes]
# Exit 0: passed; 1: failed; 77: skipped (no Chromium on this machine).
set -euo pipefail

if [ $# -lt 2 ] || [ $# -gt 4 ]; then
  echo "usage: check_replay.sh <replay.html> <expected bodies> [min non-background pixels] [min mesh shapes]" >&2
  exit 2
fi
page=$1 expected=$2 min_pixels=${3:-5000} min_meshes=${4:-0}
[ -f "$page" ] || { echo "check_replay: no such file: $page" >&2; exit 1; }

chrome=${CHROMIUM:-}
if [ -z "$chrome" ]; then
  for c in chromium chromium-browser google-chrome-stable google-chrome; do
    if command -v "$c" >/dev/null; then chrome=$(command -v "$c"); break; fi
  done
fi
if [ -z "$chrome" ]; then
  echo "check_replay: SKIPPED: no Chromium found (Debian's chromium package; scripts/install-deps installs it)"
  exit 77
fi

abs=$(cd "$(dirname "$page")" && pwd)/$(basename "$page")
url="file://${abs// /%20}"
shot="$(dirname "$abs")/replay.png"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# WebGL without a GPU: ANGLE on SwiftShader, opted into explicitly (Chromium no longer falls
# back to it on its own). The rest keeps a fresh profile quiet and off the network.
run_chrome() {
  local profile
  profile=$(mktemp -d "$work/profile.XXXXXX")
  timeout 120 "$chrome" --headless --no-sandbox --disable-gpu --use-angle=swiftshader \
    --enable-unsafe-swiftshader --disable-quic --no-first-run --disable-background-networking \
    --disable-component-update --disable-sync --disable-default-apps --mute-audio \
    --user-data-dir="$profile" "$@" 2>>"$work/chrome.log"
}

fail() {
  echo "check_replay: FAILED: $*" >&2
  echo "--- chromium's log (last lines) ---" >&2
  tail -n 15 "$work/chrome.log" >&2 || true
  exit 1
}

run_chrome --window-size=1280,720 --virtual-time-budget=5000 --dump-dom "$url" >"$work/dom.html" ||
  fail "chromium exited with $? on --dump-dom"
body=$(grep -o '<body[^>]*>' "$work/dom.html" | head -n 1 || true)
attr() { sed -n "s/.* data-$1=\"\([^\"]*\)\".*/\1/p" <<<"$body"; }
rendered=$(attr rendered) objects=$(attr objects) nonbg=$(attr nonbg-pixels) meshes=$(attr meshes)
body_pixels=$(attr body-pixels) error=$(attr error)

echo "check_replay: rendered=${rendered:-?} objects=${objects:-?} (expected $expected)" \
  "nonbg-pixels=${nonbg:-?} body-pixels=${body_pixels:-?} meshes=${meshes:-?}"
[ -z "$error" ] || fail "the page reported an error: $error"
[ "$rendered" = 1 ] || fail "the page did not report a rendered frame (no data-rendered=\"1\")"
[ "$objects" = "$expected" ] || fail "the page drew $objects bodies, expected $expected"
[ "${meshes:-0}" -ge "$min_meshes" ] || fail "the page drew ${meshes:-0} mesh shapes, expected >= $min_meshes"
[ "${nonbg:-0}" -ge "$min_pixels" ] || fail "only ${nonbg:-0} non-background pixels (want >= $min_pixels)"
[ "${body_pixels:-0}" -ge $((min_pixels / 5)) ] ||
  fail "only ${body_pixels:-0} pixels of bodies (want >= $((min_pixels / 5)))"

rm -f "$shot"
# The picture shows the cell 60 % into the run (#at= opens the page paused there).
(cd "$work" && run_chrome --window-size=1280,720 --hide-scrollbars --virtual-time-budget=3000 \
  --screenshot="$shot" "$url#at=0.6" >/dev/null) || fail "chromium exited with $? on --screenshot"
[ -s "$shot" ] || fail "no screenshot written to $shot"
echo "check_replay: passed; screenshot: $shot"
