#!/usr/bin/env bash
# roadcast-view through its real clients, on a live pipeline (the four services, two trajectory
# workers so that every frame's forecasts come in two shards, a synthetic replay): Foxglove's own
# WebSocket client (@foxglove/ws-protocol) subscribes and checks every SceneUpdate against
# Foxglove's published schema; headless Chromium (Debian's, driven by playwright-core) loads the
# page in a 1,280-pixel window, pauses and steps it, pans, zooms and follows an agent. The view
# draws the tests' two-lane map (LOCAL, from a map_projector_info.yaml) at the ring's centre.
# view_vs_frames.py then checks the scenes and the page's drawing against the rc/agents frames
# roadcast-echo printed: same agents at the same positions, the numbers printed, the colours
# drawn, every stage's health in a table that fits, the map as sent and drawn, the view moved as
# the user asked. The screenshots are kept in OUT_DIR.
set -u
root=$1 services=$2 replay=$3 view=$4 echo_tool=$5 out_dir=$6
needs_npm=playwright-core
. "$root/tests/interop/npm_client_test.sh"
chromium=${CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$chromium" ]; then
  echo "no Chromium at $chromium: tools/setup-deps.sh installs Debian's chromium"
  exit 77
fi
domain=79
for s in graph spectral behavior; do
  "$services/roadcast-$s" --domain $domain --log-level warn & pids+=($!)
done
for i in 0 1; do
  printf 'shard_count: 2\nshard_index: %d\n' $i > "$work/shard$i.pbtxt"
  "$services/roadcast-trajectory" --domain $domain --config "$work/shard$i.pbtxt" --log-level warn & pids+=($!)
done
# A map under the ring (the tests' two lanes, at its centre), as Autoware's loader gets one.
printf 'projector_type: Local\n' > "$work/map_projector_info.yaml"
"$view" --domain $domain --port 0 --log-level info --map "$root/tests/maps/two_lanes_local.osm" \
  --projector-info "$work/map_projector_info.yaml" > "$work/view.log" 2>&1 & pids+=($!)
"$echo_tool" rc/agents --domain $domain --json --liveliness 0 > "$work/agents.jsonl" & pids+=($!)
port=$(view_port "$work/view.log") || exit 1
# Six readers of rc/agents: graph, the two workers, behavior, the view, echo.
"$replay" --domain $domain --synthetic --agents 40 --loop --rate 1 --wait-subscribers 6 --log-level warn > "$work/replay.log" 2>&1 & pids+=($!)
node "$node_dir/view_client.js" "ws://127.0.0.1:$port" 30 "$work/scenes.jsonl" || fail=1
node "$node_dir/view_page.js" "http://127.0.0.1:$port/" "$work" 5 || fail=1
kill -TERM "${pids[@]}"; wait "${pids[@]}" 2>/dev/null
pids=()
python3 "$root/tests/interop/view_vs_frames.py" "$work/scenes.jsonl" "$work/page.json" "$work/agents.jsonl" \
  "$work/scenes.jsonl.map.json" || fail=1
mkdir -p "$out_dir" && cp "$work/view.png" "$work/view-following.png" "$out_dir/" 2>/dev/null && echo "screenshots: $out_dir/view.png, view-following.png"
grep "stopped" "$work/view.log"
exit $fail
