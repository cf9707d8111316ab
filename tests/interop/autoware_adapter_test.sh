#!/usr/bin/env bash
# roadcast-autoware against its inputs, through the real decoders: a live pipeline under ROS 2's
# naming (two trajectory workers, so every frame's forecasts come in two shards) with the adapter,
# recorded by roadcast-record; @mcap/core reads the recording (CRCs, index) and ROS 2's decoders
# read every PredictedObjects by the Autoware definitions stored in it, to its last byte; then
# autoware_vs_inputs.py checks each against the recorded rc/agents frame and trajectory forecasts
# of its stamp, field for field (and that a changed value fails the check), and that every sample
# roadcast-echo --json printed of the adapter's topic is in the recording, equal field for field.
# Prints the adapter's added latency: the recorder's receive time of PredictedObjects less that of
# the frame's last shard.
set -u
root=$1 services=$2 replay=$3 record=$4 echo_tool=$5
needs_npm=@mcap/core
. "$root/tests/interop/npm_client_test.sh"
export ROADCAST_TOPIC_NAMING=ros2
domain=77
for i in 0 1; do
  printf 'shard_count: 2\nshard_index: %d\n' $i > "$work/shard$i.pbtxt"
  "$services/roadcast-trajectory" --domain $domain --config "$work/shard$i.pbtxt" --log-level info > "$work/trajectory$i.log" 2>&1 & pids+=($!)
done
"$services/roadcast-autoware" --domain $domain --log-level info > "$work/autoware.log" 2>&1 & pids+=($!)
"$record" rc/agents rc/trajectory_forecast rt/perception/object_recognition/objects --domain $domain --out "$work/aw.mcap" \
  --chunk-age 0.2 --log-level info > "$work/record.log" 2>&1 & rec=$!
"$echo_tool" rt/perception/object_recognition/objects --domain $domain --json > "$work/echo.jsonl" & echo_pid=$!
# The replay starts once the recorder has discovered both trajectory writers and the adapter's,
# those writers have matched their readers (the adapter and the recorder on each worker's, the
# recorder and the echo on the adapter's), and four subscribers are on rc/agents (two workers, the
# adapter, the recorder).
for _ in $(seq 200); do
  sleep 0.1
  [ "$(grep -c '/roadcast/trajectory_forecast: writer .* discovered' "$work/record.log")" -ge 2 ] &&
    grep -q '/perception/object_recognition/objects: writer .* discovered' "$work/record.log" && break
done
wait_matched "$work/trajectory0.log" rc/trajectory_forecast 2 && wait_matched "$work/trajectory1.log" rc/trajectory_forecast 2 &&
  wait_matched "$work/autoware.log" rt/perception/object_recognition/objects 2 || fail=1
"$replay" --domain $domain --synthetic --agents 20 --duration 4 --rate 2 --wait-subscribers 4 --log-level info > "$work/replay.log" 2>&1 || fail=1
frames=$(sed -n 's/.*done: \([0-9]*\) frames.*/\1/p' "$work/replay.log")
# Under load the last frames' forecasts come late: wait (up to 15 s) until roadcast-echo has
# printed as many PredictedObjects as frames were sent, then a moment for the recorder too.
for _ in $(seq 150); do
  [ "$(wc -l < "$work/echo.jsonl")" -ge "${frames:-0}" ] && break
  sleep 0.1
done
sleep 0.5
kill -INT $rec $echo_pid; wait $rec $echo_pid
kill -TERM "${pids[@]}"; wait "${pids[@]}" 2>/dev/null
pids=()
node "$node_dir/mcap_check.js" "$work/aw.mcap" --decode /roadcast/agents --decode /roadcast/trajectory_forecast \
  --decode /perception/object_recognition/objects > "$work/aw.json" || { echo "aw.mcap: $(head -c 600 "$work/aw.json")"; fail=1; }
python3 "$root/tests/interop/autoware_vs_inputs.py" "$work/aw.json" "${frames:-0}" "$work/echo.jsonl" || fail=1
[ -n "${KEEP_WORK:-}" ] && echo "work: $work"
exit $fail
