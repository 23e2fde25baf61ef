#!/bin/sh
# interrupt_run.sh CENTRIC SCENE OUT SIGNAL: runs the scene paced at wall time, sends SIGNAL
# (INT or TERM) at a random moment of its first two seconds, and checks what Ctrl-C promises:
# exit code 130, summary.json "status": "interrupted" with no limit broken, every output written.
set -u
centric=$1 scene=$2 out=$3 sig=$4
rm -rf "$out"
"$centric" run "$scene" --realtime --quiet --out "$out" &
pid=$!
delay=$(awk -v r="$(od -An -N2 -tu2 /dev/urandom)" 'BEGIN { printf "%.3f", 0.2 + (r % 1800) / 1000 }')
sleep "$delay"
kill -"$sig" "$pid"
wait "$pid"
code=$?
echo "SIG$sig after $delay s: exit code $code"
fail() { echo "$1"; cat "$out/summary.json" 2>/dev/null | head -30; exit 1; }
[ "$code" -eq 130 ] || fail "expected exit code 130"
grep -q '"status": "interrupted"' "$out/summary.json" || fail "summary.json does not say interrupted"
grep -q "\"error\": \"interrupted by SIG$sig: cancelled at " "$out/summary.json" || fail "summary.json does not say why"
grep -q '"limit_violations": 0' "$out/summary.json" || fail "a limit was broken while stopping"
for f in trace.csv joints.svg replay.html; do [ -s "$out/$f" ] || fail "$f was not written"; done
echo "outputs written, robots stopped within their limits"
