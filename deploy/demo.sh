#!/usr/bin/env bash
# The README's main command: builds if needed, starts the four RoadCast services and a replay of
# the synthetic default (or of the dataset paths given), shows live forecasts and every stage's
# status, and after --duration seconds (default 20) or Ctrl-C stops everything it started. On the
# synthetic default its trajectory stage reads the lanes of the synthetic road's lanelet2 map.
#
#   ./deploy/demo.sh [--duration S] [--rate R] [--secure] [--view] [DATASET_PATH ...]
#
# --view also starts roadcast-view (with the synthetic road as a lanelet2 map, on the synthetic
# default): the live page at http://127.0.0.1:8765/ (opened in a browser
# when the desktop has one) and the same stream for Foxglove (a Foxglove WebSocket connection to
# ws://127.0.0.1:8765); ROADCAST_VIEW_PORT picks the port (0: any free one).
# DDS stays on loopback (deploy/dds/roadcast-loopback.xml). --secure makes a throwaway keystore
# (roadcast-keystore create) and runs every process under DDS Security as its own identity, on
# deploy/dds/roadcast-secure-loopback.xml. ROADCAST_DEMO_DOMAIN picks the domain (default 42);
# ROADCAST_SKIP_BUILD=1 uses an existing build.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="${ROADCAST_BUILD_DIR:-$root/build}"
domain="${ROADCAST_DEMO_DOMAIN:-42}"
duration=20
rate=1
secure=0
view=0
view_port="${ROADCAST_VIEW_PORT:-8765}"
paths=()
while [ $# -gt 0 ]; do
  case "$1" in
    --duration) duration=$2; shift 2 ;;
    --rate) rate=$2; shift 2 ;;
    --secure) secure=1; shift ;;
    --view) view=1; shift ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) paths+=("$1"); shift ;;
  esac
done

if [ "${ROADCAST_SKIP_BUILD:-0}" != 1 ]; then
  "$root/tools/build.sh" roadcast-graph roadcast-trajectory roadcast-spectral roadcast-behavior \
    roadcast-replay roadcast-echo roadcast-keystore roadcast-view
fi

logs=$(mktemp -d)
if [ $secure -eq 1 ]; then
  "$build/bin/roadcast-keystore" create "$logs/keystore" --days 1 --domain-min "$domain" --domain-max "$domain"
  "$build/bin/roadcast-keystore" verify "$logs/keystore" >"$logs/keystore-verify.txt"
  # Every program below runs as its own identity of it (their default --identity).
  export ROADCAST_KEYSTORE="$logs/keystore"
  export ROADCAST_SECURITY_REQUIRED=1  # and none of them may run without it
fi
pids=()
stop_all() {
  trap - INT TERM EXIT
  [ ${#pids[@]} -eq 0 ] && return
  kill -TERM "${pids[@]}" 2>/dev/null || true
  for _ in $(seq 30); do
    alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && break
    sleep 0.1
  done
  kill -KILL "${pids[@]}" 2>/dev/null || true
  wait 2>/dev/null || true
  [ -f "$logs/view.log" ] && echo "demo: $(grep -o 'roadcast-view stopped.*' "$logs/view.log")"
  echo "demo: stopped every process it started (logs in $logs)"
}
trap stop_all EXIT
trap 'exit 0' INT TERM

echo "demo: domain $domain, four services, replay of ${paths[*]:-the synthetic default} for ${duration} s$([ $secure -eq 1 ] && echo ", under DDS Security (keystore $logs/keystore)")"
trajectory_args=()
if [ ${#paths[@]} -eq 0 ]; then
  # The synthetic road as a lanelet2 map: the trajectory stage serves the shipped stream 1 model
  # that reads its lanes (rc/status says "... on the map's lanes"), and the view draws it.
  "$build/bin/roadcast-replay" --synthetic --write-map "$logs/synthetic_road.osm" --log-level warn
  cat >"$logs/trajectory.pbtxt" <<EOF
map { path: "synthetic_road.osm" projector_info: "map_projector_info.yaml" }
lanes_model_path: "$build/share/roadcast/models/stream1-lanes-synthetic.rcmodel"
EOF
  trajectory_args=(--config "$logs/trajectory.pbtxt")
fi
for s in graph trajectory spectral behavior; do
  args=()
  [ $s = trajectory ] && args=("${trajectory_args[@]}")
  "$build/bin/roadcast-$s" --domain "$domain" "${args[@]}" >"$logs/$s.log" 2>&1 &
  pids+=($!)
done
readers=3  # of rc/agents: graph, trajectory, behavior
if [ $view -eq 1 ]; then
  view_args=(--domain "$domain" --port "$view_port")
  if [ ${#paths[@]} -eq 0 ]; then
    view_args+=(--map "$logs/synthetic_road.osm" --projector-info "$logs/map_projector_info.yaml")
  fi
  "$build/bin/roadcast-view" "${view_args[@]}" >"$logs/view.log" 2>&1 &
  pids+=($!)
  readers=4
  url=
  for _ in $(seq 100); do
    url=$(sed -n 's|.* \(http://[0-9.:]*/\) .*|\1|p' "$logs/view.log")
    [ -n "$url" ] && break
    kill -0 "${pids[-1]}" 2>/dev/null || { echo "demo: roadcast-view did not start:"; cat "$logs/view.log"; exit 1; }
    sleep 0.1
  done
  echo "demo: live view at $url (Foxglove: a Foxglove WebSocket connection to ws://${url#http://})"
  if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && command -v xdg-open >/dev/null; then xdg-open "$url" >/dev/null 2>&1 || true; fi
fi
"$build/bin/roadcast-echo" rc/trajectory_forecast --domain "$domain" --every 10 &
pids+=($!)
"$build/bin/roadcast-echo" rc/behavior --domain "$domain" --every 10 &
pids+=($!)
replay_args=(--domain "$domain" --rate "$rate" --loop --wait-subscribers "$readers" --log-level warn)
if [ ${#paths[@]} -eq 0 ]; then replay_args+=(--synthetic); else replay_args+=("${paths[@]}"); fi
"$build/bin/roadcast-replay" "${replay_args[@]}" >"$logs/replay.log" 2>&1 &
pids+=($!)

sleep "$duration" &
wait $! || true
echo "demo: status of every stage"
# Transient local: every stage's latest status arrives at once, then their periodic ones.
"$build/bin/roadcast-echo" rc/status --domain "$domain" --timeout 3 || true
