#!/usr/bin/env bash
# ROS 2's own decoders from npm (tests/node/ros2_decode.js) read a sample of every RoadCast topic
# type, serialized as RoadCast's writers serialize it (ros2_cdr_samples), by the message package's
# .msg files, and roadcast-autoware's PredictedObjects and the TrackedObjects RoadCast reads by
# Autoware's and ROS 2's definitions (ros2/interfaces): each decodes to its end, writes back to the same bytes, and holds the values
# written.
set -u
root=$1 samples=$2
node_dir=$root/tests/node
if [ ! -d "$node_dir/node_modules/@foxglove/rosmsg2-serialization" ]; then
  echo "the npm decoders are not installed: tools/setup-deps.sh puts them in tests/node/node_modules"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$samples" "$work" || exit 1
out=$(node "$node_dir/ros2_decode.js" "$work" "$root/ros2/roadcast_msgs/msg" "$root"/ros2/interfaces/*/msg)
rc=$?
echo "$out" | cut -c1-240
[ $rc -eq 0 ] || { echo "a sample did not decode, or did not write back to its own bytes"; exit 1; }
[ "$(echo "$out" | grep -c '"same":true')" -eq 9 ] || { echo "not every topic type was read"; exit 1; }
fail=0
check() { echo "$out" | grep "\"type\":\"$1\"" | grep -qF "$2" || { echo "$1 decoded without $2"; fail=1; }; }
check AgentFrame '"source_id":"ros2-check","stamp_ns":"1700000000123456789","sequence_number":"42"'
check AgentFrame '"id":"1001","agent_class":3,"x_m":13.5,"y_m":-4.25,"heading_rad":0.5,"has_velocity":false'
check TrafficGraph '"edges":[{"row_i":0,"row_j":1,"weight":0.25}]'
check SpectrumForecast '"agent_method":["stream2-synthetic","persistence"]'
check TrajectoryForecast '"shard_index":1,"shard_count":2'
check TrajectoryForecast '"probability":0.25,"mean_x_m":[14,15,16],"mean_y_m":[-3,-2.5,-2],"sigma_x_m":[0.5,0.75,1]'
check BehaviorForecast '"agent_id":"1001","label":2,"theta_rate":0.125'
check ServiceStatus '"state":1'
check ServiceStatus '"rejected":[{"reason":"unknown_class","count":"3"}],"events":[{"event":"source_evicted_idle","count":"2"}]'
check LoadProbe '"payload":[1,2,3,250]'
check PredictedObjects '"header":{"stamp":{"sec":1700000000,"nanosec":123456789},"frame_id":"map"}'
check PredictedObjects '"object_id":{"uuid":[0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15]},"existence_probability":0.875,"classification":[{"label":2,"probability":1}]'
check PredictedObjects '"initial_pose_with_covariance":{"pose":{"position":{"x":12.5,"y":-3.25,"z":0},"orientation":{"x":0,"y":0,"z":0.2474039592545229,"w":0.9689124217106448}},"covariance":[0,0.01,0.02'
check PredictedObjects '"initial_twist_with_covariance":{"twist":{"linear":{"x":7,"y":-0.5,"z":0}'
check PredictedObjects '"covariance":[900,0,0,0,0,0,0,400,0'
check PredictedObjects '"time_step":{"sec":0,"nanosec":100000000},"confidence":0.25}'
check PredictedObjects '"shape":{"type":0,"footprint":{"points":[]},"dimensions":{"x":9.5,"y":2.5,"z":3.5}}'
check PredictedObjects '"label":7'
check TrackedObjects '"header":{"stamp":{"sec":1700000001,"nanosec":250000000},"frame_id":"map"}'
check TrackedObjects '"existence_probability":0.625,"classification":[{"label":3,"probability":0.75}]'
check TrackedObjects '"twist":{"linear":{"x":6.5,"y":0.25,"z":0}'
check TrackedObjects '"accel":{"linear":{"x":-0.5,"y":0,"z":0}'
check TrackedObjects '"orientation_availability":1,"is_stationary":true'
check TrackedObjects '"shape":{"type":2,"footprint":{"points":[{"x":2.25,"y":-1,"z":0}]},"dimensions":{"x":0,"y":0,"z":3.25}}'
exit $fail
