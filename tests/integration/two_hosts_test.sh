#!/usr/bin/env bash
# Two computers of a vehicle, stood in for by two network namespaces joined by one veth pair (each
# with its own /dev/shm and loopback, no route beyond the pair): host A (10.77.0.1) runs the Fast DDS
# Discovery Server, the graph and behavior services and a consumer of rc/trajectory_forecast; host B
# (10.77.0.2) the trajectory and spectral services, the replay and a consumer of rc/behavior.
# MODE discovery-server: every program loads deploy/dds/roadcast-two-hosts.xml, and killing the
# server (kill -9) and starting it again must break no matched endpoint (the consumers lose no
# sample) while a participant that joined when it was down is served once it is back. MODE
# static-peers: each host's programs load deploy/dds/roadcast-vehicle-network.xml filled in as its
# comment says (the host's address, the other host as peer). Both: forecasts flow across the
# hosts, and every packet on the link goes between the two hosts' addresses (ctest also runs it
# under outside_loopback_guard.sh: nothing on this machine's own interfaces).
#   two_hosts_test.sh SOURCE_DIR BIN_DIR DOMAIN MODE
set -u
source_dir=$(cd "$1" && pwd) bin=$(cd "$2" && pwd) domain=$3 mode=$4
case $mode in discovery-server|static-peers) ;; *) echo "MODE is discovery-server or static-peers, not $mode"; exit 2 ;; esac
[ "$(id -u)" -eq 0 ] || { echo "skipped: network namespaces need root"; exit 77; }
for tool in fast-discovery-server tcpdump unshare nsenter ip python3; do
  command -v $tool >/dev/null || { echo "$tool is missing: tools/setup-deps.sh installs it"; exit 1; }
done
config=$source_dir/deploy/config
work=$(mktemp -d /tmp/roadcast-two-hosts.XXXXXX)
if [ $mode = discovery-server ]; then
  profile_a=$source_dir/deploy/dds/roadcast-two-hosts.xml profile_b=$profile_a
else
  fill() { sed -e "s/VEHICLE_INTERFACE_ADDRESS/$1/" -e "s/PEER_HOST_ADDRESS/$2/" "$source_dir/deploy/dds/roadcast-vehicle-network.xml" >"$3"; }
  profile_a=$work/host-a.xml profile_b=$work/host-b.xml
  fill 10.77.0.1 10.77.0.2 "$profile_a" && fill 10.77.0.2 10.77.0.1 "$profile_b" || exit 1
fi
hosts=() programs=()
stop() { # PIDS...: signal and wait for exactly these (a bare wait would wait for the hosts too)
  local signal=$1; shift
  [ $# -gt 0 ] || return 0
  kill -$signal "$@" 2>/dev/null; wait "$@" 2>/dev/null
}
cleanup() {
  stop TERM "${programs[@]}"
  stop KILL "${hosts[@]}"  # the namespaces, and the veth pair with them
  [ -n "${ROADCAST_KEEP_TWO_HOSTS_TEST:-}" ] && echo "kept $work" || rm -rf "$work"
}
trap cleanup EXIT
fail=0
check() { # CONDITION MESSAGE...
  if ! eval "$1"; then shift; echo "FAILED: $*"; fail=1; fi
}

# A host: a process in a network and a mount namespace of its own (its own /dev/shm, so shared
# memory cannot carry what the link should), which every program of the host enters.
# Ready once it sleeps: its namespaces made, its /dev/shm mounted, its loopback up.
start_host() {
  unshare --net --mount --propagation private sh -c \
    'mount -t tmpfs -o size=64m roadcast-host-shm /dev/shm && ip link set lo up && exec sleep infinity' >/dev/null 2>&1 &
  started=$!; hosts+=($started)
  for _ in $(seq 100); do [ "$(cat /proc/$started/comm 2>/dev/null)" = sleep ] && return 0; sleep 0.05; done
  echo "a host did not come up"; exit 1
}
start_host; host_a=$started
start_host; host_b=$started
# $enter: the command prefix that runs a program on HOST, in the test's folder (nsenter would
# start it in /).
enter_host() { enter=(nsenter -t "$1" -n -m -- sh -c 'cd "$0" && exec "$@"' "$work"); }
on() { enter_host "$1"; shift; "${enter[@]}" "$@"; }
# The same in the background, its output to OUT and ERR (folder-relative): $started is its pid,
# the program's own (nsenter and sh exec it), so that a signal reaches the program.
spawn() { # HOST OUT ERR PROGRAM ARGS...
  local out=$2 err=$3
  enter_host "$1"; shift 3
  "${enter[@]}" "$@" >"$work/$out" 2>"$work/$err" &
  started=$!; programs+=($started)
}
link_a=rc${domain}a link_b=rc${domain}b
ip link del $link_a 2>/dev/null  # left by a run killed before it moved the ends
ip link add $link_a type veth peer name $link_b || { echo "cannot make the veth pair"; exit 1; }
ip link set $link_a netns $host_a && ip link set $link_b netns $host_b || { echo "cannot move the veth ends"; exit 1; }
# No IPv6 on the link: the kernel's own neighbour discovery and MLD would multicast on it.
on $host_a sh -c "sysctl -qw net.ipv6.conf.$link_a.disable_ipv6=1 && ip addr add 10.77.0.1/24 dev $link_a && ip link set $link_a up" || exit 1
on $host_b sh -c "sysctl -qw net.ipv6.conf.$link_b.disable_ipv6=1 && ip addr add 10.77.0.2/24 dev $link_b && ip link set $link_b up" || exit 1

# Everything on the link, seen from A's end (both directions), from before the first program.
spawn $host_a tcpdump.out tcpdump.log tcpdump -i $link_a -Z root -n -U -w link.pcap
for _ in $(seq 100); do grep -q "listening on" "$work/tcpdump.log" && break; sleep 0.05; done

# The server keeps a backup of what it learnt in its folder, and a restarted server takes it up
# again: without it the clients, which still hold the server as matched, never tell it again what
# they had told it, and a newcomer met no one for the minute measured (docs/hosts.md, "More than one host").
# Its transport is the shipped loopback profile with A's address added, as its comment tells a
# vehicle to do: so the server listens on those two addresses alone.
mkdir -p "$work/server"
sed 's|<address>127.0.0.1</address>|&<address>10.77.0.1</address>|' "$source_dir/deploy/dds/roadcast-discovery-server-loopback.xml" \
  >"$work/server/transport.xml"
start_server() { # LOG
  spawn $host_a $1 $1 sh -c 'cd server && exec fast-discovery-server -i 0 -l 10.77.0.1 -p 11811 -b -x transport.xml'
  server=$started
}
[ $mode = discovery-server ] && start_server server.log
run() { # HOST NAME PROGRAM ARGS...: a program of the pipeline, its log NAME.log
  local host=$1 name=$2 profile=$profile_a; shift 2
  [ "$host" = "$host_b" ] && profile=$profile_b
  spawn $host $name.out $name.log "$@" --domain $domain --dds-profile "$profile"
}
run $host_a graph $bin/roadcast-graph --config $config/graph.pbtxt
run $host_a behavior $bin/roadcast-behavior --config $config/behavior.pbtxt
run $host_b trajectory $bin/roadcast-trajectory --config $config/trajectory.pbtxt
run $host_b spectral $bin/roadcast-spectral --config $config/spectral.pbtxt
run $host_a forecasts_on_a $bin/roadcast-echo rc/trajectory_forecast --json --timeout 120
run $host_b behavior_on_b $bin/roadcast-echo rc/behavior --json --timeout 120
run $host_b replay $bin/roadcast-replay --synthetic --agents 20 --loop --rate 1 --wait-subscribers 2 --log-level warn

samples() { local n; n=$(grep -c '"stamp_ns"' "$work/$1.out" 2>/dev/null); echo "${n:-0}"; }
wait_for_samples() { # NAME COUNT SECONDS
  local end=$((SECONDS + $3))
  while [ "$(samples $1)" -lt "$2" ] && [ $SECONDS -lt $end ]; do sleep 0.1; done
  [ "$(samples $1)" -ge "$2" ]
}
check 'wait_for_samples forecasts_on_a 20 60' "host A's consumer had fewer than 20 trajectory forecasts from host B in 60 s"
check 'wait_for_samples behavior_on_b 20 30' "host B's consumer had fewer than 20 behavior samples from host A"
echo "[ measured ] across the link: $(samples forecasts_on_a) trajectory forecasts on A, $(samples behavior_on_b) behavior samples on B"
if [ $mode = discovery-server ]; then
  # The server's port (11811 = 2E23) bound on 127.0.0.1 and 10.77.0.1 (0100007F, 01004D0A in A's
  # /proc/net/udp), never on every address (00000000): the transport profile held.
  bound=$(on $host_a cat /proc/net/udp | awk '$2 ~ /:2E23$/ {print $2}' | sort | paste -sd' ')
  check '[ "$bound" = "0100007F:2E23 01004D0A:2E23" ]' "the server's port is bound on ($bound), not on 127.0.0.1 and 10.77.0.1 alone"
fi

# A consumer's samples: sequence numbers without a gap, some stamped while the server was down
# and some after its restart.
lost_no_sample() { # CONSUMER KILLED_AT RESTARTED_AT
  python3 - "$work/$1.out" "$2" "$3" "$1" <<'PY'
import json, sys
path, killed, restarted, name = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
samples = [json.loads(line) for line in open(path) if '"stamp_ns"' in line]
sequence = [s["sequence_number"] for s in samples]
gaps = [(a, b) for a, b in zip(sequence, sequence[1:]) if b != a + 1]
stamps_s = [s["stamp_ns"] * 1e-9 for s in samples]
down = sum(killed < t < restarted for t in stamps_s)
after = sum(t > restarted for t in stamps_s)
print(f"[ measured ] {name}: {len(samples)} samples, {down} while the server was down, {after} after its restart, gaps {gaps[:3]}")
ok = not gaps and down >= 20 and after >= 10
if not ok: print(f"FAILED: {name}'s samples went missing or stopped around the server's restart")
sys.exit(0 if ok else 1)
PY
}

if [ $mode = discovery-server ]; then
  # The server dies; 2 s later a newcomer on B asks for rc/graph (from A); 2 s later the server is back.
  kill -KILL $server; wait $server 2>/dev/null
  killed_at=$(date +%s.%N)
  sleep 2
  run $host_b newcomer $bin/roadcast-echo rc/graph --json --count 5 --timeout 60
  newcomer=$started
  sleep 2
  restarted_at=$(date +%s.%N)
  start_server restarted-server.log
  wait $newcomer; newcomer_code=$?
  served_at=$(date +%s.%N)
  sleep 2  # the consumers go on after the restart
  stop INT "${programs[@]}"; programs=()
  lost_no_sample forecasts_on_a $killed_at $restarted_at || fail=1
  lost_no_sample behavior_on_b $killed_at $restarted_at || fail=1
  check '[ $newcomer_code -eq 0 ]' "a participant that joined while the server was down had $(samples newcomer) rc/graph samples 60 s after (exit $newcomer_code)"
  # It met the others through the server: nothing from before the server was back.
  if [ $newcomer_code -eq 0 ]; then
    first_stamp_ns=$(grep -m1 -o '"stamp_ns":[0-9]*' "$work/newcomer.out" | cut -d: -f2)
    check "python3 -c 'import sys; sys.exit(0 if $first_stamp_ns * 1e-9 > $restarted_at - 0.1 else 1)'" \
      "the newcomer had rc/graph from before the server was back: discovery went around the server"
    echo "[ measured ] the newcomer's 5th rc/graph sample $(python3 -c "print(f'{$served_at - $restarted_at:.2f}')") s after the server's restart"
  fi
else
  stop INT "${programs[@]}"; programs=()
fi

# The link: RTPS both ways, discovery through the server's port, and nothing but the two hosts.
count() { tcpdump -r "$work/link.pcap" -n "$1" 2>/dev/null | wc -l; }
a_to_b=$(count 'udp and src host 10.77.0.1 and dst host 10.77.0.2')
b_to_a=$(count 'udp and src host 10.77.0.2 and dst host 10.77.0.1')
to_server=$(count 'udp and dst host 10.77.0.1 and dst port 11811')
stray=$(count 'not arp and not (src host 10.77.0.1 and dst host 10.77.0.2) and not (src host 10.77.0.2 and dst host 10.77.0.1)')
echo "[ measured ] the link: $a_to_b UDP packets A to B, $b_to_a B to A, $to_server to the server's port, $stray other"
check '[ $a_to_b -gt 100 ] && [ $b_to_a -gt 100 ]' "too little crossed the link"
[ $mode = discovery-server ] && check '[ $to_server -gt 0 ]' "no discovery through the server's port"
check '[ $stray -eq 0 ]' "packets besides the two hosts' unicast: $(tcpdump -r "$work/link.pcap" -n 'not arp and not (src host 10.77.0.1 and dst host 10.77.0.2) and not (src host 10.77.0.2 and dst host 10.77.0.1)' 2>/dev/null | head -3)"
if [ $fail -ne 0 ]; then
  for log in "$work"/*.log; do echo "--- $(basename "$log")"; tail -5 "$log"; done
fi
exit $fail
