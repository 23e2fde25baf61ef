#!/bin/sh
# interrupt_search.sh CENTRIC SCENE OUT: runs a scene whose first motion is planned by a search
# that cannot succeed (`planning_time: 60`, no budget of checks to end it sooner), sends
# SIGTERM after 1 s and checks that the search ended with the task: exit code 130 within 2 s of
# the signal, summary.json "status": "interrupted", the outputs written.
set -u
centric=$1 scene=$2 out=$3
rm -rf "$out"
"$centric" run "$scene" --quiet --out "$out" &
pid=$!
sleep 1
start=$(date +%s%N)
kill -TERM "$pid"
wait "$pid"
code=$?
ms=$(( ($(date +%s%N) - start) / 1000000 ))
echo "SIGTERM during the search: exit code $code after $ms ms"
fail() { echo "$1"; cat "$out/summary.json" 2>/dev/null | head -30; exit 1; }
[ "$code" -eq 130 ] || fail "expected exit code 130"
[ "$ms" -le 2000 ] || fail "the search did not end with the task (more than 2 s after the signal)"
grep -q '"status": "interrupted"' "$out/summary.json" || fail "summary.json does not say interrupted"
for f in trace.csv joints.svg replay.html; do [ -s "$out/$f" ] || fail "$f was not written"; done
echo "the search ended with the task"
