#!/usr/bin/env bash
# Interop: RoadCast (Fast DDS) publishes, a consumer built with Cyclone DDS from idl/roadcast.idl
# subscribes, on loopback. rc/agents straight from the replay, rc/behavior from the services.
set -u
root=$1 services=$2 replay=$3 subscriber=$4
domain=72
export CYCLONEDDS_URI="file://$root/deploy/dds/cyclonedds-loopback.xml"
work=$(mktemp -d)
pids=()
trap 'kill -TERM "${pids[@]}" 2>/dev/null; wait 2>/dev/null; rm -rf "$work"' EXIT
for s in graph spectral behavior; do
  "$services/roadcast-$s" --domain $domain --log-level warn & pids+=($!)
done
"$subscriber" rc/agents $domain 10 60 > "$work/agents.txt" & sa=$!
"$subscriber" rc/behavior $domain 10 60 > "$work/behavior.txt" & sb=$!
# Discovery across vendors can take a while: replay in a loop until both consumers have their
# samples. Three subscribers on rc/agents: roadcast-graph, roadcast-behavior (its learned
# classifier reads rc/agents) and the Cyclone consumer.
"$replay" --domain $domain --synthetic --agents 30 --duration 4 --rate 4 --loop --wait-subscribers 3 --log-level warn &
pids+=($!)
wait $sa; ra=$?
wait $sb; rb=$?
head -3 "$work/agents.txt" "$work/behavior.txt"
fail=0
[ $ra -eq 0 ] && grep -q "agents 30" "$work/agents.txt" || { echo "Cyclone got no rc/agents"; fail=1; }
[ $rb -eq 0 ] && grep -q "method behavior-synthetic agents 30" "$work/behavior.txt" || { echo "Cyclone got no rc/behavior"; fail=1; }
exit $fail
