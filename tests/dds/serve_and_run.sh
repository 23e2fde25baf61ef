#!/bin/sh
# serve_and_run.sh CENTRIC SCENE DOMAIN OUT MODE: `centric serve SCENE` and
# `centric run SCENE --control dds` as two processes on loopback (CYCLONEDDS_URI set by the
# test), on DDS domain DOMAIN:
#   same    the run succeeds and every object ends where a local run puts it (1e-4 m, 1e-4 rad);
#           serve ends with exit code 0 on SIGTERM
#   killed  serve is killed (SIGKILL) mid-run: the run fails naming the robot whose joint state
#           stopped, within 100 ms of the last one
#   silent  the run is killed (SIGKILL) mid-motion: serve stops its robots and says why
#   physics as same, with `serve --physics`: the robots driven in MuJoCo, no physics failure
set -u
centric=$1 scene=$2 domain=$3 out=$4 mode=$5
rm -rf "$out" && mkdir -p "$out"
fail() { echo "FAIL: $1"; for f in "$out"/*.txt; do echo "--- $f"; cat "$f"; done; exit 1; }
serve_args=""
[ "$mode" = physics ] && serve_args="--physics"
# shellcheck disable=SC2086  # serve_args is empty or one word
"$centric" serve "$scene" --domain "$domain" $serve_args >"$out/serve.txt" 2>&1 &
serve=$!
trap 'kill -KILL $serve 2>/dev/null' EXIT
"$centric" run "$scene" --control dds --domain "$domain" --out "$out/remote" >"$out/run.txt" 2>&1 &
run=$!
# Mid-motion: 2 s after the first step (a 4.8 s line) began (the progress is flushed every 50 ms).
mid_motion() {
  i=0
  while ! grep -q '^\[1/3\]' "$out/run.txt" && [ $i -lt 300 ]; do sleep 0.05; i=$((i + 1)); done
  sleep 2
}
case $mode in
same | physics)
  wait $run || fail "the remote run failed"
  kill -TERM $serve
  wait $serve || fail "serve did not end with exit code 0 on SIGTERM"
  "$centric" run "$scene" --quiet --out "$out/local" >"$out/local.txt" 2>&1 || fail "the local run failed"
  python3 - "$out/local/summary.json" "$out/remote/summary.json" <<'PY' || fail "the final poses differ"
import json, sys
local, remote = (json.load(open(p)) for p in sys.argv[1:3])
worst = 0.0
for name, pose in local["final_poses"].items():
    other = remote["final_poses"][name]
    worst = max([worst] + [abs(a - b) for k in ("xyz", "quat_wxyz") for a, b in zip(pose[k], other[k])])
print(f"{len(local['final_poses'])} objects, largest difference {worst:.3g}; control time local "
      f"{local['sim_duration_s']:.3f} s, remote {remote['sim_duration_s']:.3f} s")
sys.exit(0 if worst <= 1e-4 and remote["status"] == "succeeded" else 1)
PY
  if [ "$mode" = physics ]; then
    grep -q "^physics: .* 0 failure(s)$" "$out/serve.txt" || fail "serve's physics saw a failure"
    grep "^physics: " "$out/serve.txt"
  fi
  ;;
killed)
  mid_motion
  kill -KILL $serve
  wait $run
  code=$?
  [ $code -eq 1 ] || fail "the run ended with exit code $code, expected 1 (task failed)"
  grep -q "no joint state from 'ur10e' for 100 ms" "$out/run.txt" || fail "the run does not name the robot"
  grep -q '"status": "failed"' "$out/remote/summary.json" || fail "summary.json does not say failed"
  echo "the run failed: $(grep -o "no joint state from '[a-z0-9]*' for 100 ms" "$out/run.txt")"
  ;;
silent)
  mid_motion
  kill -KILL $run
  sleep 1
  kill -TERM $serve
  wait $serve
  grep -q "no heartbeat from the commander for 250 ms: stopping 'ur10e'" "$out/serve.txt" ||
    fail "serve did not stop its robot"
  echo "serve: $(grep -o "no heartbeat.*" "$out/serve.txt")"
  ;;
esac
