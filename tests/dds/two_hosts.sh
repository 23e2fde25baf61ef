#!/bin/sh
# two_hosts.sh CENTRIC SCENE DOMAIN OUT: two network namespaces joined by a veth pair stand for
# two machines, each running a controller (`centric serve --robots left` on host a, `... right` on
# host b, started 1 s later, so their clocks count from different zeros); the commander on host
# a runs scenes/load_sharing.yaml over both. The run succeeds, every object ends where a local
# run puts it (1e-4 m), and while the shared piece moves the distance between the two tools
# changes by at most 1 mm (a start 4 ms apart at the piece's 0.25 m/s). Where the kernel offers
# netem, the veth pair delays by 1 ms each way and loses 0.2 %.
# Needs root (network namespaces): otherwise it says why and exits 77, which ctest counts as
# skipped.
set -u
centric=$1 scene=$2 domain=$3 out=$4
skip() { echo "skipped: $1"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "network namespaces need root"
command -v ip >/dev/null || skip "no ip(8) (iproute2)"
a=centric_a_$$ b=centric_b_$$ va=cva$$ vb=cvb$$
ip netns add $a 2>/dev/null || skip "this machine refuses network namespaces"
ip netns add $b
pids=""
cleanup() { for p in $pids; do kill -KILL "$p" 2>/dev/null; done; ip netns del $a; ip netns del $b; }
trap cleanup EXIT
rm -rf "$out" && mkdir -p "$out"
fail() { echo "FAIL: $1"; for f in "$out"/*.txt; do echo "--- $f"; cat "$f"; done; exit 1; }
ip link add $va netns $a type veth peer name $vb netns $b || fail "no veth pair"
ip -n $a addr add 10.213.0.1/24 dev $va
ip -n $b addr add 10.213.0.2/24 dev $vb
for ns in $a $b; do ip -n $ns link set lo up; done
ip -n $a link set $va up
ip -n $b link set $vb up
if tc -n $a qdisc add dev $va root netem delay 1ms loss 0.2% 2>/dev/null &&
   tc -n $b qdisc add dev $vb root netem delay 1ms loss 0.2% 2>/dev/null; then
  echo "netem: 1 ms each way, 0.2 % loss"
else
  echo "netem: not offered by this kernel, the veth pair neither delays nor loses"
fi
# Each side's DDS on its veth only, unicast to both addresses.
uri() {
  echo "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"$1\"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><Peers><Peer address=\"10.213.0.1\"/><Peer address=\"10.213.0.2\"/></Peers></Discovery></Domain></CycloneDDS>"
}
CYCLONEDDS_URI=$(uri $va) ip netns exec $a "$centric" serve "$scene" --robots left --domain "$domain" >"$out/serve_a.txt" 2>&1 &
pids="$pids $!"
sleep 1
CYCLONEDDS_URI=$(uri $vb) ip netns exec $b "$centric" serve "$scene" --robots right --domain "$domain" >"$out/serve_b.txt" 2>&1 &
pids="$pids $!"
CYCLONEDDS_URI=$(uri $va) ip netns exec $a "$centric" run "$scene" --control dds --domain "$domain" \
  --out "$out/remote" >"$out/run.txt" 2>&1 || fail "the run across two hosts failed"
"$centric" run "$scene" --quiet --out "$out/local" >"$out/local.txt" 2>&1 || fail "the local run failed"
python3 - "$out/local/summary.json" "$out/remote/summary.json" <<'PY' || fail "the final poses differ"
import json, sys
local, remote = (json.load(open(p)) for p in sys.argv[1:3])
worst = max(abs(a - b) for name, pose in local["final_poses"].items() for k in ("xyz", "quat_wxyz")
            for a, b in zip(pose[k], remote["final_poses"][name][k]))
print(f"final poses: largest difference {worst:.3g}; control time local {local['sim_duration_s']:.3f} s, "
      f"across two hosts {remote['sim_duration_s']:.3f} s")
sys.exit(0 if worst <= 1e-4 and remote["status"] == "succeeded" else 1)
PY
skew=$(python3 "$(dirname "$0")/shared_line_skew.py" "$out/remote/trace.csv" box1 left_cup right_cup) ||
  fail "no shared motion in the trace"
echo "while box1 moved the tools' distance changed by at most ${skew% *} m (box1 at up to ${skew#* } m/s)"
python3 -c "import sys; sys.exit(0 if float('${skew% *}') <= 1e-3 else 1)" || fail "the shared line was not synchronized"
