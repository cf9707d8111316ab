#!/usr/bin/env bash
# Interop: RoadCast (Fast DDS) publishes, a consumer built with Cyclone DDS subscribes, on loopback.
# The consumer is built as docs/topics.md tells a user to, from the IDL for other vendors that the
# build stages in share/roadcast/idl/ and installs. rc/agents straight from the replay, rc/behavior from the services.
# Then the same pipeline under DDS Security: the Cyclone consumer, without credentials, receives
# nothing over the whole replay while a secured roadcast-echo gets its samples. Then under ROS 2's
# topic naming: Cyclone reads rt/roadcast/trajectory_forecast.
set -u
root=$1 services=$2 replay=$3 vendor_idl=$4 echo_tool=$5 keystore_tool=$6
domain=72
export CYCLONEDDS_URI="file://$root/deploy/dds/cyclonedds-loopback.xml"
work=$(mktemp -d)
pids=()
trap 'kill -TERM "${pids[@]}" 2>/dev/null; wait 2>/dev/null; rm -rf "$work"' EXIT
cp "$root/tests/interop/cyclone_subscriber.c" "$work/my_reader.c"
(cd "$work" && idlc -Wno-implicit-extensibility "$vendor_idl" && cc my_reader.c roadcast.c -lddsc -o my_reader) ||
  { echo "the reader does not build from $vendor_idl by the documented commands"; exit 1; }
subscriber=$work/my_reader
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
kill -TERM "${pids[@]}"; wait "${pids[@]}" 2>/dev/null
pids=()

# ROS 2's naming, switched on for every RoadCast program by ROADCAST_TOPIC_NAMING (the trajectory
# service by its config): the topics are
# rt/roadcast/<name> and unkeyed. The Cyclone reader (ROS 2's type names) gets whole trajectory
# forecasts, every service's rc/status still reaches the echo although that topic is unkeyed now,
# and a reader of the native rc/trajectory_forecast gets nothing.
domain=68
export ROADCAST_TOPIC_NAMING=ros2
ros=(--domain $domain --log-level warn)
for s in graph spectral behavior; do
  "$services/roadcast-$s" "${ros[@]}" & pids+=($!)
done
# The trajectory service takes the naming from its config instead (topic_naming: ROS2).
echo "topic_naming: ROS2" > "$work/trajectory-ros2.pbtxt"
env -u ROADCAST_TOPIC_NAMING "$services/roadcast-trajectory" "${ros[@]}" --config "$work/trajectory-ros2.pbtxt" & pids+=($!)
"$subscriber" rt/roadcast/trajectory_forecast $domain 5 60 > "$work/ros-trajectory.txt" & st=$!
"$echo_tool" rc/status "${ros[@]}" --count 16 --timeout 60 > "$work/ros-status.txt" & ss=$!
ROADCAST_TOPIC_NAMING=native "$echo_tool" rc/trajectory_forecast "${ros[@]}" --count 1 --timeout 30 > "$work/native-trajectory.txt" & sn=$!
# Three subscribers on rt/roadcast/agents: the graph, trajectory and behavior services.
"$replay" "${ros[@]}" --synthetic --agents 30 --duration 4 --rate 4 --loop --wait-subscribers 3 & pids+=($!)
wait $st; rt=$?
wait $ss; rs=$?
wait $sn; rn=$?
head -2 "$work/ros-trajectory.txt"
echo "ROS 2 naming: status from $(grep -o 'roadcast-[a-z]*' "$work/ros-status.txt" | sort -u | tr '\n' ' ')"
[ $rt -eq 0 ] && grep -q "^rt/roadcast/trajectory_forecast .* agents 30 modes [1-9]" "$work/ros-trajectory.txt" ||
  { echo "Cyclone got no rt/roadcast/trajectory_forecast"; fail=1; }
for s in graph trajectory spectral behavior; do
  [ $rs -eq 0 ] && grep -q "roadcast-$s" "$work/ros-status.txt" || { echo "no rt/roadcast/status of roadcast-$s"; fail=1; }
done
[ $rn -ne 0 ] && [ ! -s "$work/native-trajectory.txt" ] || { echo "a native reader got rc/trajectory_forecast under ROS 2's naming"; fail=1; }
exit $fail
