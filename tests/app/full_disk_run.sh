#!/bin/bash
# full_disk_run.sh CENTRIC SCENE OUT: runs the scene with files limited to 1 MiB (ulimit -f),
# as on a disk that fills while the outputs are written: exit code 3, the message names the
# file, and neither a partial trace.csv nor an older run's is left to pass for this run's; nor
# a summary.json (written last: a folder with one has every output).
set -u
centric=$1 scene=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
echo "an older run's trace" > "$out/trace.csv"
echo '{"status": "succeeded"}' > "$out/summary.json"
trap '' XFSZ  # a write past the limit fails (EFBIG) instead of the signal ending the program
err=$( (ulimit -f 1024 && exec "$centric" run "$scene" --quiet --trace-every 1 --out "$out") 2>&1 >/dev/null)
code=$?
fail() { echo "$1"; echo "stderr: $err"; ls -la "$out"; exit 1; }
[ "$code" -eq 3 ] || fail "exit code $code, expected 3"
case $err in
  *"centric: trace.csv: cannot write '$out/trace.csv': File too large"*) ;;
  *) fail "the message does not name trace.csv and why" ;;
esac
[ ! -e "$out/trace.csv" ] || fail "trace.csv is left behind"
[ ! -e "$out/trace.csv.partial" ] || fail "trace.csv.partial is left behind"
[ ! -e "$out/summary.json" ] || fail "summary.json is left behind, as if the outputs were complete"
echo "exit code 3, trace.csv named, nothing half-written left"
