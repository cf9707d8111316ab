#!/usr/bin/env bash
# Runs a command while tcpdump watches every network interface but loopback for RTPS, multicast
# or IGMP traffic of DDS domain DOMAIN; fails when any packet is seen or the command fails.
#   outside_loopback_guard.sh DOMAIN COMMAND [ARG ...]
# Needs root and tcpdump (tools/setup-deps.sh installs it); without them it skips (exit 77).
set -u
domain=$1; shift
[ "$(id -u)" -eq 0 ] || { echo "skipped: capturing packets needs root"; exit 77; }
command -v tcpdump >/dev/null || { echo "skipped: no tcpdump"; exit 77; }
ifaces=$(ip -o link show up | awk -F': ' '{print $2}' | cut -d@ -f1 | grep -v '^lo$')
[ -n "$ifaces" ] || { echo "skipped: no interface besides loopback"; exit 77; }

work=$(mktemp -d)
captures=()
trap 'kill -INT "${captures[@]}" 2>/dev/null; wait 2>/dev/null; rm -rf "$work"' EXIT
# What leaves the machine (-Q out) to the RTPS ports of this domain (7400 + 250 * domain and the
# next 250) or of domain 0, to any multicast group, and IGMP joins. Destination ports only: another
# program's DNS query from an ephemeral port that happens to lie in the range is not RTPS.
low=$((7400 + 250 * domain)); high=$((low + 249))
filter="igmp or (udp and (dst net 224.0.0.0/4 or dst portrange 7400-7650 or dst portrange $low-$high))"
for i in $ifaces; do
  tcpdump -i "$i" -Q out -n -U -w "$work/$i.pcap" "$filter" 2>"$work/$i.log" &
  captures+=($!)
done
# Start the command only once every capture is listening.
for i in $ifaces; do
  for _ in $(seq 100); do grep -q "listening on" "$work/$i.log" && break; sleep 0.05; done
done

"$@"
rc=$?
sleep 1  # late packets (a last discovery announcement) still count
kill -INT "${captures[@]}"; wait "${captures[@]}" 2>/dev/null
captures=()

fail=0
for i in $ifaces; do
  n=$(tcpdump -r "$work/$i.pcap" -n 2>/dev/null | wc -l)
  echo "$i: $n packet(s) of RTPS, multicast or IGMP"
  [ "$n" -eq 0 ] || { tcpdump -r "$work/$i.pcap" -n 2>/dev/null | head -5; fail=1; }
done
[ $rc -eq 0 ] || { echo "the command failed ($rc)"; fail=1; }
exit $fail
