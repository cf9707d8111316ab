#!/usr/bin/env bash
# RoadCast in place of Autoware's prediction, end to end as in a vehicle: roadcast-replay --as
# tracked-objects plays synthetic traffic as Autoware's tracker (TrackedObjects on its topic),
# roadcast-autoware-input makes each message an rc/agents frame, the trajectory service forecasts
# it, and roadcast-autoware (tracker {}) publishes PredictedObjects. roadcast-record records the
# tracker's topic, the frames and the objects under ROS 2's naming; @mcap/core reads the file and
# ROS 2's decoders read every message by Autoware's definitions stored in it; then
# tracker_chain_check.py holds every PredictedObjects to the TrackedObjects of its stamp: no frame
# lost, each object the tracker's (UUID, classification, shape, existence probability) with a path.
#
# With a lanelet2 map (LOCAL projector; MAP and DOMAIN after the four programs' arguments), as
# RoadCast in place of Autoware's map_based_prediction: the trajectory worker runs MAP_BASED on it,
# the replay plays cars driving that map's two lanes (an INTERACTION track file written here), and
# the check also holds every forecast to the method and every path point to the map's lanelets.
#
# With a recording as well (RECORDING after DOMAIN: an INTERACTION vehicle file of ../shared/data,
# its map in latitude and longitude, UTM about 0, 0), the replay plays the first RECORDED_FRAMES
# (100) of it, and the check holds to the lanelets the paths of the agents the method had on the
# map. Skipped when the recording is absent.
set -u
root=$1 services=$2 replay=$3 record=$4 map=${5:-} domain=${6:-66} recording=${7:-}
if [ -n "$recording" ] && [ ! -f "$recording" ]; then
  echo "no recording at $recording (the shared INTERACTION data): skipped"
  exit 77
fi
needs_npm=@mcap/core
. "$root/tests/interop/npm_client_test.sh"
export ROADCAST_TOPIC_NAMING=ros2
printf 'tracker {}\n' > "$work/autoware.pbtxt"
scene=(--synthetic --agents 20 --duration 4)
map_check=()
trajectory_config=()
if [ -n "$map" ]; then
  printf 'predictor: MAP_BASED\nmap { path: "%s" projector { type: LOCAL } }\n' "$map" > "$work/trajectory.pbtxt"
  trajectory_config=(--config "$work/trajectory.pbtxt")
  # Six cars in the two lanes (y 1.75 and 5.25 m), 2.5 to 4.5 m/s from x 0 to 5 m, for 4 s: a 5 s
  # forecast stays short of the upper lane's end at 50 m.
  python3 - "$work/vehicle_tracks_000.csv" <<'PY'
import sys
with open(sys.argv[1], "w") as f:
    f.write("track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width\n")
    for k in range(40):
        for car in range(6):
            speed, y = 2.5 + 0.4 * car, 1.75 if car % 2 == 0 else 5.25
            f.write(f"{car + 1},{k + 1},{k * 100},car,{2.5 * (car // 2) + speed * 0.1 * k:.3f},{y},{speed},0,0,4.5,1.8\n")
PY
  scene=("$work/vehicle_tracks_000.csv")
  map_check=(--map "$map")
fi
check_python=python3
if [ -n "$recording" ]; then
  printf 'predictor: MAP_BASED\nmap { path: "%s" projector { type: UTM } }\n' "$map" > "$work/trajectory.pbtxt"
  scene=("$recording" --max-frames "${RECORDED_FRAMES:-100}")
  map_check=(--map "$map" --recorded)
  check_python=/usr/bin/python3  # Debian's, with Debian's python3-pyproj to place the map's nodes
fi
"$services/roadcast-autoware-input" --domain $domain --log-level info > "$work/input.log" 2>&1 & pids+=($!)
"$services/roadcast-trajectory" "${trajectory_config[@]}" --domain $domain --log-level info > "$work/trajectory.log" 2>&1 & pids+=($!)
"$services/roadcast-autoware" --domain $domain --config "$work/autoware.pbtxt" --log-level info > "$work/autoware.log" 2>&1 & pids+=($!)
"$services/roadcast-echo" rt/perception/object_recognition/tracking/objects --json --domain $domain --timeout 60 \
  > "$work/echo.jsonl" 2> "$work/echo.log" & pids+=($!)
"$record" rt/perception/object_recognition/tracking/objects rc/agents rc/trajectory_forecast rt/perception/object_recognition/objects --domain $domain \
  --out "$work/chain.mcap" --chunk-age 0.2 --log-level info > "$work/record.log" 2>&1 & rec=$!
# The replay starts once the recorder has discovered the input's and the adapter's writers, the
# writers between the programs have matched their readers (the trajectory worker, the adapter and
# the recorder on rc/agents, the adapter and the recorder on the forecasts, the recorder on the
# adapter's), and four subscribers are on the tracker's topic (the input, the adapter,
# roadcast-echo, the recorder).
for _ in $(seq 200); do
  sleep 0.1
  grep -q '/roadcast/agents: writer .* discovered' "$work/record.log" &&
    grep -q '/perception/object_recognition/objects: writer .* discovered' "$work/record.log" && break
done
wait_matched "$work/input.log" rc/agents 3 && wait_matched "$work/trajectory.log" rc/trajectory_forecast 2 &&
  wait_matched "$work/autoware.log" rt/perception/object_recognition/objects 1 || fail=1
"$replay" --as tracked-objects --domain $domain "${scene[@]}" --rate 2 --wait-subscribers 4 \
  --log-level info > "$work/replay.log" 2>&1 || { echo "replay: $(tail -3 "$work/replay.log")"; fail=1; }
frames=$(sed -n 's/.*done: \([0-9]*\) frames.*/\1/p' "$work/replay.log")
sleep 1.5
kill -INT $rec; wait $rec
kill -TERM "${pids[@]}"; wait "${pids[@]}" 2>/dev/null
pids=()
node "$node_dir/mcap_check.js" "$work/chain.mcap" --decode /perception/object_recognition/tracking/objects --decode /roadcast/agents \
  --decode /roadcast/trajectory_forecast --decode /perception/object_recognition/objects > "$work/chain.json" ||
  { echo "chain.mcap: $(head -c 600 "$work/chain.json")"; fail=1; }
"$check_python" "$root/tests/interop/tracker_chain_check.py" "$work/chain.json" "${frames:-0}" "${map_check[@]}" --echo "$work/echo.jsonl" || fail=1
if [ $fail -ne 0 ]; then
  for log in input trajectory autoware record echo; do echo "--- $log.log"; tail -5 "$work/$log.log"; done
fi
[ -n "${KEEP_WORK:-}" ] && echo "work: $work"
exit $fail
