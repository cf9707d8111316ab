#!/usr/bin/env bash
# Interop: RoadCast (Fast DDS) publishes, a consumer built with Cyclone DDS from idl/roadcast.idl
# subscribes, on loopback. rc/agents straight from the replay, rc/behavior from the services.
# Then the same pipeline under DDS Security: the Cyclone consumer, without credentials, receives
# nothing over the whole replay while a secured roadcast-echo gets its samples.
set -u
root=$1 services=$2 replay=$3 subscriber=$4 echo_tool=$5 keystore_tool=$6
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
kill -TERM "${pids[@]}"; wait "${pids[@]}" 2>/dev/null
pids=()

domain=99
"$keystore_tool" --log-level warn create "$work/keystore" || exit 1
secured=(--domain $domain --keystore "$work/keystore" --log-level warn)
for s in graph spectral behavior; do
  "$services/roadcast-$s" "${secured[@]}" & pids+=($!)
done
"$subscriber" rc/agents $domain 1 30 > "$work/secured-agents.txt" & sa=$!
"$subscriber" rc/behavior $domain 1 30 > "$work/secured-behavior.txt" & sb=$!
"$echo_tool" rc/behavior "${secured[@]}" --count 20 --timeout 60 > "$work/secured-echo.txt" & se=$!
"$replay" "${secured[@]}" --synthetic --agents 30 --duration 4 --rate 4 --loop --wait-subscribers 2 & pids+=($!)
wait $se; re=$?
wait $sa $sb
echo "secured: roadcast-echo $(wc -l < "$work/secured-echo.txt") behavior samples; Cyclone $(wc -l < "$work/secured-agents.txt") agents, $(wc -l < "$work/secured-behavior.txt") behavior"
[ $re -eq 0 ] || { echo "the secured echo got no rc/behavior: the secured pipeline did not run"; fail=1; }
[ -s "$work/secured-agents.txt" ] && { echo "Cyclone without credentials got secured rc/agents"; fail=1; }
[ -s "$work/secured-behavior.txt" ] && { echo "Cyclone without credentials got secured rc/behavior"; fail=1; }
exit $fail
