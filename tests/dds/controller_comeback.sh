#!/bin/sh
# controller_comeback.sh CENTRIC SCENE DOMAIN OUT: tests/dds/scenes/two_controllers.yaml with
# each robot on a controller process of its own (`centric serve --robots left`, `... right`)
# and one commander (`centric run --control dds`). While the commander waits after box1, the
# right controller is killed (SIGKILL): box2, which the right robot would get there sooner,
# goes to the left one, the selection naming the right one out of service. During the next
# wait the right controller starts again: box3, which only the right robot reaches, is its.
set -u
centric=$1 scene=$2 domain=$3 out=$4
rm -rf "$out" && mkdir -p "$out"
fail() { echo "FAIL: $1"; for f in "$out"/*.txt; do echo "--- $f"; cat "$f"; done; exit 1; }
serve() { "$centric" serve "$scene" --robots "$1" --domain "$domain" >>"$out/serve_$1.txt" 2>&1 & }
serve left
left=$!
serve right
right=$!
trap 'kill -KILL $left $right 2>/dev/null' EXIT
"$centric" run "$scene" --control dds --domain "$domain" --out "$out/run" >"$out/run.txt" 2>&1 &
run=$!
# Until the progress shows step $1 begun (flushed every 50 ms), at most 60 s.
until_step() {
  i=0
  while ! grep -q "^\[$1/5\]" "$out/run.txt" && [ $i -lt 1200 ]; do sleep 0.05; i=$((i + 1)); done
  grep -q "^\[$1/5\]" "$out/run.txt" || fail "step $1 did not begin"
}
until_step 2
kill -KILL $right
until_step 4
serve right
right=$!
wait $run || fail "the run failed"
kill -TERM $left $right
python3 - "$out/run/summary.json" <<'PY' || fail "the pieces did not go where the controllers were"
import json, sys
summary = json.load(open(sys.argv[1]))
moves = [c for c in summary["commands"] if c["text"].startswith("move")]
by = [c["robots"] for c in moves]
print("moved by", by)
out_of_service = [s for s in moves[1].get("selection", []) if "right+right_cup: out of service: no joint state from 'right'" in s]
print(out_of_service[0] if out_of_service else "box2's selection does not name the right robot out of service")
sys.exit(0 if by == [["left"], ["left"], ["right"]] and out_of_service and summary["status"] == "succeeded" else 1)
PY
