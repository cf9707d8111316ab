#!/usr/bin/env bash
# `cmake --install` into a throwaway prefix, then the whole pipeline from the installed files alone:
# the four services (the installed configs, no --dds-profile: each must find the installed loopback
# profile and models beside itself), a synthetic replay and roadcast-echo, in a mount namespace where
# the source and build trees are hidden under empty folders. Also: the layout, the unit written with
# the prefix's paths, and no path of either tree inside an installed file.
set -u
source_dir=$(cd "$1" && pwd) build_dir=$(cd "$2" && pwd) domain=$3
if ! unshare --mount true 2>/dev/null; then
  echo "unshare --mount is not allowed here (needs root): cannot hide the trees"
  exit 77
fi
prefix=$(mktemp -d /tmp/roadcast-install.XXXXXX)
trap 'rm -rf "$prefix"' EXIT
fail=0
cmake --install "$build_dir" --prefix "$prefix" >"$prefix.log" 2>&1 || { echo "cmake --install failed"; cat "$prefix.log"; exit 1; }
rm -f "$prefix.log"
for f in bin/roadcast-graph bin/roadcast-trajectory bin/roadcast-spectral bin/roadcast-behavior bin/roadcast-autoware bin/roadcast-autoware-input \
         bin/roadcast-replay bin/roadcast-echo bin/roadcast-record bin/roadcast-view bin/roadcast-keystore bin/roadcast-loadtest \
         etc/roadcast/trajectory.pbtxt etc/roadcast/autoware-input.pbtxt share/roadcast/dds/roadcast-loopback.xml share/roadcast/dds/roadcast-secure-loopback.xml share/roadcast/dds/roadcast-qos.xml \
         share/roadcast/models/stream1-synthetic.rcmodel share/roadcast/models/stream2-synthetic.rcmodel \
         share/roadcast/models/behavior-synthetic.rcmodel share/roadcast/systemd/roadcast-service@.service \
         share/roadcast/systemd/roadcast.target share/roadcast/systemd/roadcast-discovery-server.service \
         share/roadcast/train/pytorch_yardstick.py share/roadcast/idl/roadcast.idl; do
  [ -s "$prefix/$f" ] || { echo "not installed: $f"; fail=1; }
done
grep -qx "ExecStart=$prefix/bin/roadcast-%i --domain \${ROADCAST_DOMAIN} --config $prefix/etc/roadcast/%i.pbtxt" \
  "$prefix/share/roadcast/systemd/roadcast-service@.service" || { echo "the unit does not start the installed program:"; grep ExecStart "$prefix/share/roadcast/systemd/roadcast-service@.service"; fail=1; }
discovery_unit="$prefix/share/roadcast/systemd/roadcast-discovery-server.service"
grep -qx "EnvironmentFile=-$prefix/etc/roadcast/roadcast.env" "$discovery_unit" &&
  grep -qx "Environment=ROADCAST_DISCOVERY_PROFILE=$prefix/share/roadcast/dds/roadcast-discovery-server-loopback.xml" "$discovery_unit" &&
  [ -s "$prefix/share/roadcast/dds/roadcast-discovery-server-loopback.xml" ] ||
  { echo "the discovery server's unit does not name the installed roadcast.env and loopback profile"; fail=1; }
# No path into the source or the build tree compiled into, or written in, anything installed.
for tree in "$source_dir" "$build_dir"; do
  if grep -rlF "$tree/" "$prefix" >/dev/null; then echo "installed files naming $tree:"; grep -rlF "$tree/" "$prefix"; fail=1; fi
done

# The pipeline, with both trees out of reach.
hide="mount -t tmpfs -o size=1m roadcast-hidden '$source_dir'"
case "$build_dir/" in "$source_dir"/*) ;; *) hide="$hide && mount -t tmpfs -o size=1m roadcast-hidden '$build_dir'" ;; esac
unshare --mount --propagation private bash -c "$hide && exec bash -s" <<SCRIPT || fail=1
set -u
[ -e "$source_dir/CMakeLists.txt" ] && { echo "the source tree is still visible"; exit 1; }
cd /
pids=()
for s in graph trajectory spectral behavior; do
  "$prefix/bin/roadcast-\$s" --domain $domain --config "$prefix/etc/roadcast/\$s.pbtxt" --log-level info >"$prefix/\$s.log" 2>&1 & pids+=(\$!)
done
"$prefix/bin/roadcast-echo" rc/trajectory_forecast --domain $domain --timeout 20 --count 5 >"$prefix/echo.txt" 2>"$prefix/echo.log" & echo_pid=\$!
"$prefix/bin/roadcast-replay" --domain $domain --synthetic --agents 20 --loop --rate 1 --wait-subscribers 3 --log-level warn >"$prefix/replay.log" 2>&1 & pids+=(\$!)
wait \$echo_pid; code=\$?
kill -TERM "\${pids[@]}"; wait "\${pids[@]}" 2>/dev/null
status=0
[ \$code -eq 0 ] || { echo "roadcast-echo exited with \$code"; cat "$prefix/echo.log"; status=1; }
forecasts=\$(grep -v liveliness "$prefix/echo.txt" | grep -c "rc/trajectory_forecast")
echo "[ measured ] \$forecasts forecasts from the installed pipeline"
[ "\$forecasts" -ge 5 ] || { echo "too few forecasts:"; head "$prefix/echo.txt"; status=1; }
grep -q "share/roadcast/dds/roadcast-loopback.xml" "$prefix/trajectory.log" || { echo "the service did not say it runs on the installed profile:"; head -5 "$prefix/trajectory.log"; status=1; }
grep -q "endpoint QoS from $prefix/share/roadcast/dds/roadcast-qos.xml" "$prefix/trajectory.log" || { echo "the service did not say it takes the installed QoS profiles:"; head -5 "$prefix/trajectory.log"; status=1; }
grep -q "stream1-synthetic" "$prefix/trajectory.log" || { echo "not the installed model:"; head -5 "$prefix/trajectory.log"; status=1; }
exit \$status
SCRIPT
exit $fail
