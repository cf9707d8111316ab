#!/usr/bin/env bash
# Runs the graph service, a replay and an echo on their default DDS profile while tcpdump
# watches every network interface but loopback for RTPS or multicast traffic; any packet fails.
# Needs root and tcpdump (tools/setup-deps.sh installs it); without them it skips (exit 77).
set -u
graph=$1 replay=$2 echo_tool=$3
domain=66
[ "$(id -u)" -eq 0 ] || { echo "skipped: capturing packets needs root"; exit 77; }
command -v tcpdump >/dev/null || { echo "skipped: no tcpdump"; exit 77; }
ifaces=$(ip -o link show up | awk -F': ' '{print $2}' | cut -d@ -f1 | grep -v '^lo$')
[ -n "$ifaces" ] || { echo "skipped: no interface besides loopback"; exit 77; }

work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; wait 2>/dev/null; rm -rf "$work"' EXIT
# RTPS ports of this domain (7400 + 250 * domain and the next 250), discovery ports of domain 0,
# any multicast, and IGMP joins.
low=$((7400 + 250 * domain)); high=$((low + 249))
filter="igmp or (udp and (dst net 224.0.0.0/4 or portrange 7400-7650 or portrange $low-$high))"
captures=()
for i in $ifaces; do
  tcpdump -i "$i" -n -U -w "$work/$i.pcap" "$filter" 2>"$work/$i.log" &
  captures+=($!)
done
# Start sending only once every capture is listening.
for i in $ifaces; do
  for _ in $(seq 100); do grep -q "listening on" "$work/$i.log" && break; sleep 0.05; done
done

"$graph" --domain $domain --log-level warn &
gpid=$!
"$echo_tool" rc/graph --domain $domain --count 20 --timeout 60 > "$work/echo.txt" &
epid=$!
"$replay" --domain $domain --synthetic --agents 30 --duration 3 --rate 5 --wait-subscribers 1 --log-level warn
rc_replay=$?
wait $epid; rc_echo=$?
kill -TERM $gpid; wait $gpid; rc_graph=$?
sleep 1  # late packets (a final discovery announcement) still count
kill -INT "${captures[@]}"; wait "${captures[@]}" 2>/dev/null

fail=0
for i in $ifaces; do
  n=$(tcpdump -r "$work/$i.pcap" -n 2>/dev/null | wc -l)
  echo "$i: $n packet(s) of RTPS, multicast or IGMP"
  [ "$n" -eq 0 ] || { tcpdump -r "$work/$i.pcap" -n 2>/dev/null | head -5; fail=1; }
done
echo "replay $rc_replay, echo $rc_echo ($(wc -l < "$work/echo.txt") samples), graph $rc_graph"
[ $rc_replay -eq 0 ] && [ $rc_echo -eq 0 ] && [ $rc_graph -eq 0 ] || fail=1
exit $fail
