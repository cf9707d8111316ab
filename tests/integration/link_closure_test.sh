#!/usr/bin/env bash
# The services link only what they run. CLOSURE (services/link_closure.txt in the build tree,
# written at configure) lists the RoadCast libraries each service links, directly or through
# another. None may link what only the tools use: training (roadcast_train), the readers and the
# simulator (roadcast_data), the evaluation, the offline reports or k-means (roadcast_eval,
# _offline, _inspect, _cluster, _loadtest), MCAP, the live view and its WebSocket server, or the
# steps of the tools (roadcast_steps_view, _json, _recording). Nor the stages of the others: each
# links its own step, and the stages and models that step runs. And no function of the tools'
# namespaces may be in a service's executable; REFERENCE, a program that has them
# (roadcast-train), shows the look-up finds them where they are.
#   link_closure_test.sh CLOSURE REFERENCE SERVICE...
set -u
closure=$1 reference=$2; shift 2
fail=0
tools_only='train|data|eval|offline|inspect|cluster|loadtest|mcap|schemas|view|websocket|steps_view|steps_json|steps_recording'
# What each service does not run, beside the tools' libraries.
declare -A not_run=(
  [roadcast-graph:]='forecast|behavior|inference|nn|autoware|steps_(trajectory|spectral|behavior|autoware)'
  [roadcast-trajectory:]='graph|autoware|steps_(graph|spectral|behavior|autoware)'
  [roadcast-spectral:]='graph|autoware|steps_(graph|trajectory|behavior|autoware)'
  [roadcast-behavior:]='graph|autoware|steps_(graph|trajectory|autoware)'
  [roadcast-autoware:]='graph|behavior|inference|nn|steps_(graph|spectral|behavior|autoware_input)'
  [roadcast-autoware-input:]='graph|behavior|inference|nn|steps_(graph|trajectory|spectral|behavior|autoware)')
while read -r service libraries; do
  [ -n "${not_run[$service]+set}" ] || { echo "FAILED: $closure names $service, which this test does not know"; fail=1; continue; }
  forbidden="^roadcast_($tools_only|${not_run[$service]})\$"
  bad=$(tr ' ' '\n' <<<"$libraries" | grep -E "$forbidden" | tr '\n' ' ')
  echo "$service links $(wc -w <<<"$libraries") RoadCast libraries${bad:+, among them $bad}"
  [ -z "$bad" ] || fail=1
done <"$closure"
[ -s "$closure" ] || { echo "FAILED: $closure lists no service"; fail=1; }

pattern='roadcast::(train|data|eval|offline|inspect|cluster)::'
defined() { nm -C --defined-only "$1" | grep -cE "$pattern"; }
n=$(defined "$reference")
echo "$(basename "$reference"): $n functions of training, readers, simulator, evaluation or reports"
[ "$n" -gt 0 ] || { echo "FAILED: the look-up found none in $(basename "$reference"), which has them"; fail=1; }
for service in "$@"; do
  n=$(defined "$service")
  echo "$(basename "$service"): $n"
  if [ "$n" -ne 0 ]; then nm -C --defined-only "$service" | grep -E "$pattern" | head -5; fail=1; fi
done
exit $fail
