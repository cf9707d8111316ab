#!/usr/bin/env bash
# roadcast-record's MCAP files, checked by Foxglove's own reader and ROS 2's decoders from npm
# (tests/node/mcap_check.js):
# 1. A live pipeline under ROS 2's naming recorded whole: a valid indexed file (CRCs, index,
#    statistics), the ros2 profile, every topic's samples decoding by the message package's .msg
#    files and equal, field for field, to what roadcast-echo --json printed for them; the writers'
#    QoS in offered_qos_profiles. Then the recording as a regression fixture: its rc/agents replayed
#    (recorded stamps) through fresh services give the same forecasts, recorded again.
# 2. Native naming, zstd chunks: an omgidl schema, every frame, decompressed by the reader.
# 3. A recorder killed by SIGKILL while recording: every message of the complete chunks is read by
#    a streaming reader, none missing before the cut; the indexed reader and roadcast-replay refuse
#    the file.
# 4. A full disk (a 3 MiB tmpfs; root only): the recorder stops by itself, exit 1, with the error
#    and what the file holds; the file holds every frame of its whole chunks and nothing else, read
#    by Foxglove's reader; a second recorder refuses to replace the file without --overwrite.
set -u
root=$1 services=$2 replay=$3 record=$4 echo_tool=$5
needs_npm=@mcap/core
. "$root/tests/interop/npm_client_test.sh"
check=$node_dir/mcap_check.js
topics=(agents graph spectrum_forecast trajectory_forecast behavior status)

# Waits until FILE's line count has stayed the same, and above 0, for 2 s (at most 40 s).
wait_settled() {
  local last=-1 same=0 n
  for _ in $(seq 80); do
    n=$(wc -l < "$1")
    if [ "$n" -gt 0 ] && [ "$n" -eq "$last" ]; then same=$((same + 1)); else same=0; fi
    [ $same -ge 4 ] && return 0
    last=$n
    sleep 0.5
  done
  echo "$1 did not settle"
  return 1
}

# Waits until the recorder's LOG says it discovered a writer on each /roadcast/TOPIC (at most 20 s).
wait_discovered() {
  local log=$1 t; shift
  for _ in $(seq 200); do
    sleep 0.1
    for t in "$@"; do grep -q "/roadcast/$t: writer .* discovered" "$log" || continue 2; done
    return 0
  done
  echo "the recorder did not discover writers on all of: $*"
}

# Starts the services on domain $1, each logging to $work/<service>-$2.log.
start_services() {
  for s in graph trajectory spectral behavior; do
    "$services/roadcast-$s" --domain "$1" --log-level info > "$work/$s-$2.log" 2>&1 & pids+=($!)
  done
}

stop() { kill -"$1" "${@:2}" 2>/dev/null; wait "${@:2}" 2>/dev/null; }

# --- 1. live pipeline, ROS 2 naming -----------------------------------------------------------
export ROADCAST_TOPIC_NAMING=ros2
domain=69
start_services $domain live
service_pids=("${pids[@]}")
"$record" --domain $domain --out "$work/live.mcap" --chunk-age 0.2 --log-level info > "$work/live.log" 2>&1 & rec=$!
echo_pids=()
for t in "${topics[@]}"; do
  # The replay's writer offers no liveliness lease: the echo of rc/agents requests none.
  lease=(); [ $t = agents ] && lease=(--liveliness 0)
  "$echo_tool" "rc/$t" --domain $domain --json "${lease[@]}" > "$work/echo-$t.jsonl" & echo_pids+=($!)
done
# The replay starts once the recorder has discovered every service's writers (it logs each), those
# writers have matched their readers (the recorder and an echo each, and the spectral service on
# rc/graph), and five subscribers are on rc/agents: the graph, trajectory and behavior services,
# the recorder, the echo.
wait_discovered "$work/live.log" graph trajectory_forecast spectrum_forecast behavior status
wait_matched "$work/graph-live.log" rc/graph 3 && wait_matched "$work/trajectory-live.log" rc/trajectory_forecast 2 &&
  wait_matched "$work/spectral-live.log" rc/spectrum_forecast 2 && wait_matched "$work/behavior-live.log" rc/behavior 2 || fail=1
"$replay" --domain $domain --synthetic --agents 20 --duration 3 --rate 2 --wait-subscribers 5 --log-level info > "$work/replay.log" 2>&1
frames=$(sed -n 's/.*done: \([0-9]*\) frames.*/\1/p' "$work/replay.log")
wait_settled "$work/echo-behavior.jsonl" && wait_settled "$work/echo-trajectory_forecast.jsonl" || fail=1
stop INT $rec "${echo_pids[@]}"
stop TERM "${service_pids[@]}"
pids=()
node "$check" "$work/live.mcap" $(for t in "${topics[@]}"; do echo --decode /roadcast/$t; done) > "$work/live.json" ||
  { echo "live.mcap: $(head -c 600 "$work/live.json")"; fail=1; }
python3 - "$work/live.json" "$frames" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1])); frames = int(sys.argv[2])
c = d["channels"]
print(f"live.mcap: profile {d.get('profile')!r}, {d.get('chunks')} chunks, " + ", ".join(f"{t} {v['count']}" for t, v in c.items()))
ok = d.get("profile") == "ros2" and set(c) == {f"/roadcast/{t}" for t in ["agents", "graph", "spectrum_forecast", "trajectory_forecast", "behavior", "status"]}
ok &= c["/roadcast/agents"]["count"] == frames
ok &= all(v["schema_encoding"] == "ros2msg" and v["schema_name"].startswith("roadcast_msgs/msg/") and v["message_encoding"] == "cdr" for v in c.values())
qos = {t: v["metadata"]["offered_qos_profiles"] for t, v in c.items()}
# The services' writers as discovered: status transient local, the forecasts with a 0.5 s liveliness lease.
ok &= "durability: 1" in qos["/roadcast/status"] and "reliability: 1\n  durability: 2" in qos["/roadcast/agents"]
ok &= "liveliness_lease_duration:\n    sec: 0\n    nsec: 500000000" in qos["/roadcast/trajectory_forecast"]
if not ok:
    print("live.mcap is not the recording expected:", {t: (v["count"], v["schema_name"], qos[t][:80]) for t, v in c.items()})
sys.exit(0 if ok else 1)
PY
python3 "$root/tests/interop/mcap_vs_echo.py" "$work/live.json" "$work"/echo-*.jsonl || fail=1

# The recording replayed with its stamps through fresh services, their output recorded again.
start_services $domain again
service_pids=("${pids[@]}")
"$record" rc/trajectory_forecast rc/behavior --domain $domain --out "$work/again.mcap" --log-level info > "$work/again.log" 2>&1 & rec=$!
"$echo_tool" rc/behavior --domain $domain --json > "$work/again-behavior.jsonl" & again_echo=$!
wait_discovered "$work/again.log" trajectory_forecast behavior
wait_matched "$work/trajectory-again.log" rc/trajectory_forecast 1 && wait_matched "$work/behavior-again.log" rc/behavior 2 || fail=1
"$replay" "$work/live.mcap" --recorded-stamps --domain $domain --rate 2 --wait-subscribers 3 --log-level warn || fail=1
wait_settled "$work/again-behavior.jsonl" || fail=1
stop INT $rec $again_echo
stop TERM "${service_pids[@]}"
pids=()
node "$check" "$work/again.mcap" --decode /roadcast/trajectory_forecast --decode /roadcast/behavior > "$work/again.json" || fail=1
python3 "$root/tests/interop/mcap_same_forecasts.py" "$work/live.json" "$work/again.json" /roadcast/trajectory_forecast /roadcast/behavior || fail=1

# --- 2. native naming, zstd --------------------------------------------------------------------
unset ROADCAST_TOPIC_NAMING
domain=78
"$record" rc/agents --domain $domain --out "$work/native.mcap" --compression zstd --count 25 --log-level warn & rec=$!
"$replay" --domain $domain --synthetic --agents 20 --duration 2.5 --rate 4 --wait-subscribers 1 --log-level warn || fail=1
wait $rec || { echo "the recorder did not stop after --count"; fail=1; }
node "$check" "$work/native.mcap" > "$work/native.json" || { echo "native.mcap: $(head -c 600 "$work/native.json")"; fail=1; }
python3 - "$work/native.json" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1])); c = d["channels"].get("rc/agents", {})
print(f"native.mcap: profile {d.get('profile')!r}, compression {d.get('compression')}, rc/agents {c.get('count')} ({c.get('schema_encoding')} {c.get('schema_name')})")
ok = d.get("profile") == "" and d.get("compression") == ["zstd"] and c.get("count") == 25
ok &= c.get("schema_encoding") == "omgidl" and c.get("schema_name") == "roadcast_msgs::msg::AgentFrame"
sys.exit(0 if ok else 1)
PY

# --- 3. SIGKILL while recording ------------------------------------------------------------------
export ROADCAST_TOPIC_NAMING=ros2
domain=80
"$record" rc/agents --domain $domain --out "$work/killed.mcap" --chunk-age 0.2 --log-level warn & rec=$!
"$replay" --domain $domain --synthetic --agents 20 --duration 8 --rate 1 --wait-subscribers 1 --log-level warn & rep=$!
pids+=($rep)
# Killed once a few chunks are on disk, while frames still arrive.
for _ in $(seq 60); do
  n=$(node "$check" "$work/killed.mcap" --stream 2>/dev/null | python3 -c 'import json,sys; print(json.load(sys.stdin)["channels"].get("/roadcast/agents", {}).get("count", 0))' 2>/dev/null)
  [ "${n:-0}" -ge 15 ] && break
  sleep 0.25
done
kill -KILL $rec; wait $rec 2>/dev/null
kill -0 $rep 2>/dev/null || { echo "the replay ended before the recorder was killed"; fail=1; }
node "$check" "$work/killed.mcap" --stream --decode /roadcast/agents > "$work/killed.json" || { echo "killed.mcap (stream): $(head -c 600 "$work/killed.json")"; fail=1; }
python3 - "$work/killed.json" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1])); c = d["channels"].get("/roadcast/agents", {})
seqs = sorted(int(m["message"]["sequence_number"]) for m in c.get("decoded", []))
print(f"killed.mcap: complete {d.get('complete')}, {len(seqs)} frames readable, sequences {seqs[:1]}..{seqs[-1:]}")
# Every frame up to the last complete chunk: the replay's sequences 0, 1, ... without a gap.
ok = d.get("complete") is False and len(seqs) >= 15 and seqs == list(range(len(seqs)))
sys.exit(0 if ok else 1)
PY
node "$check" "$work/killed.mcap" > /dev/null && { echo "the indexed reader opened a recording cut short"; fail=1; }
refusal=$("$replay" "$work/killed.mcap" --domain $domain 2>&1)
[ $? -ne 0 ] && echo "$refusal" | grep -q "killed.mcap: at byte [0-9]*: no MCAP magic at its end: the file was cut short" ||
  { echo "roadcast-replay did not refuse the file cut short: $refusal"; fail=1; }
echo "roadcast-replay: $refusal"
stop TERM $rep
pids=()

# --- 4. a full disk ------------------------------------------------------------------------------
domain=71
disk=$work/disk
mkdir -p "$disk"
if ! mount -t tmpfs -o size=3m tmpfs "$disk" 2>"$work/mount.err"; then
  echo "4. skipped: cannot mount a tmpfs here (it needs root): $(cat "$work/mount.err")"
  exit $fail
fi
"$record" rc/agents --domain $domain --out "$disk/full.mcap" --chunk-age 0.2 --log-level info > "$work/full.log" 2>&1 & rec=$!
"$replay" --domain $domain --synthetic --agents 2000 --duration 20 --rate 1 --wait-subscribers 1 --log-level warn & rep=$!
pids+=($rep)
for _ in $(seq 300); do kill -0 $rec 2>/dev/null || break; sleep 0.1; done
kill -0 $rec 2>/dev/null && { echo "the recorder did not stop on the full disk in 30 s"; kill -KILL $rec; fail=1; }
wait $rec; code=$?
stop TERM $rep
pids=()
stopped=$(grep "recording stopped" "$work/full.log")
echo "full disk: exit $code: $stopped"
[ $code -eq 1 ] && echo "$stopped" | grep -q "cannot write $disk/full.mcap: No space left on device; $disk/full.mcap: [0-9]* messages" ||
  { echo "the recorder did not stop with the disk's error: $(tail -c 800 "$work/full.log")"; fail=1; }
held=$(echo "$stopped" | sed -n 's/.*full.mcap: \([0-9]*\) messages.*/\1/p')
stream=(); echo "$stopped" | grep -q "finished over its whole chunks" || stream=(--stream)
node "$check" "$disk/full.mcap" "${stream[@]}" --decode /roadcast/agents > "$work/full.json" || { echo "full.mcap: $(head -c 600 "$work/full.json")"; fail=1; }
python3 - "$work/full.json" "${held:-0}" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1])); held = int(sys.argv[2]); c = d["channels"].get("/roadcast/agents", {})
seqs = sorted(int(m["message"]["sequence_number"]) for m in c.get("decoded", []))
print(f"full.mcap: complete {d.get('complete')}, {len(seqs)} frames readable of the {held} the recorder reported")
sys.exit(0 if held > 0 and seqs == list(range(held)) else 1)
PY
before=$(md5sum < "$disk/full.mcap")
refusal=$("$record" rc/agents --domain $domain --out "$disk/full.mcap" --duration 1 2>&1); code=$?
[ $code -eq 78 ] && echo "$refusal" | grep -q "full.mcap exists: roadcast-record replaces a file only with --overwrite" &&
  [ "$(md5sum < "$disk/full.mcap")" = "$before" ] || { echo "an existing recording was not kept: exit $code: $refusal"; fail=1; }
umount "$disk"
exit $fail
