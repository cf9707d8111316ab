#!/usr/bin/env bash
# RoadCast in place of Autoware's prediction, end to end as in a vehicle: roadcast-replay --as
# tracked-objects plays synthetic traffic as Autoware's tracker (TrackedObjects on its topic),
# roadcast-autoware-input makes each message an rc/agents frame, the trajectory service forecasts
# it, and roadcast-autoware (tracker {}) publishes PredictedObjects. roadcast-record records the
# tracker's topic, the frames and the objects under ROS 2's naming; @mcap/core reads the file and
# ROS 2's decoders read every message by Autoware's definitions stored in it; then
# tracker_chain_check.py holds every PredictedObjects to the TrackedObjects of its stamp: no frame
# lost, each object the tracker's (UUID, classification, shape, existence probability) with a path.
set -u
root=$1 services=$2 replay=$3 record=$4
needs_npm=@mcap/core
. "$root/tests/interop/npm_client_test.sh"
export ROADCAST_TOPIC_NAMING=ros2
domain=66
printf 'tracker {}\n' > "$work/autoware.pbtxt"
"$services/roadcast-autoware-input" --domain $domain --log-level info > "$work/input.log" 2>&1 & pids+=($!)
"$services/roadcast-trajectory" --domain $domain --log-level warn & pids+=($!)
"$services/roadcast-autoware" --domain $domain --config "$work/autoware.pbtxt" --log-level info > "$work/autoware.log" 2>&1 & pids+=($!)
"$record" rt/perception/object_recognition/tracking/objects rc/agents rt/perception/object_recognition/objects --domain $domain \
  --out "$work/chain.mcap" --chunk-age 0.2 --log-level info > "$work/record.log" 2>&1 & rec=$!
# The replay starts once the recorder has discovered the input's and the adapter's writers, and
# three subscribers are on the tracker's topic (the input, the adapter, the recorder).
for _ in $(seq 200); do
  sleep 0.1
  grep -q '/roadcast/agents: writer .* discovered' "$work/record.log" &&
    grep -q '/perception/object_recognition/objects: writer .* discovered' "$work/record.log" && break
done
"$replay" --as tracked-objects --domain $domain --synthetic --agents 20 --duration 4 --rate 2 --wait-subscribers 3 \
  --log-level info > "$work/replay.log" 2>&1 || { echo "replay: $(tail -3 "$work/replay.log")"; fail=1; }
frames=$(sed -n 's/.*done: \([0-9]*\) frames.*/\1/p' "$work/replay.log")
sleep 1.5
kill -INT $rec; wait $rec
kill -TERM "${pids[@]}"; wait "${pids[@]}" 2>/dev/null
pids=()
node "$node_dir/mcap_check.js" "$work/chain.mcap" --decode /perception/object_recognition/tracking/objects --decode /roadcast/agents \
  --decode /perception/object_recognition/objects > "$work/chain.json" || { echo "chain.mcap: $(head -c 600 "$work/chain.json")"; fail=1; }
python3 "$root/tests/interop/tracker_chain_check.py" "$work/chain.json" "${frames:-0}" || fail=1
if [ $fail -ne 0 ]; then
  for log in input autoware record; do echo "--- $log.log"; tail -5 "$work/$log.log"; done
fi
[ -n "${KEEP_WORK:-}" ] && echo "work: $work"
exit $fail
