#!/usr/bin/env bash
# What an eavesdropper on loopback reads of a replay through the graph service: run once unsecured
# and once under DDS Security (UDP only: RoadCast's loopback profiles use no shared memory), each
# with tcpdump capturing the domain's RTPS ports on lo. Unsecured, the capture must hold the replay's
# source_id and an agent's x coordinate (as the 8 bytes of its double), so the search can find
# them; secured, it must hold neither.
#   plaintext_capture.sh GRAPH REPLAY ECHO KEYSTORE_TOOL DOMAIN
# Needs root and tcpdump (tools/setup-deps.sh installs it); without them it skips (exit 77).
set -u
graph=$1 replay=$2 echo_tool=$3 keystore_tool=$4 domain=$5
[ "$(id -u)" -eq 0 ] || { echo "skipped: capturing packets needs root"; exit 77; }
command -v tcpdump >/dev/null || { echo "skipped: no tcpdump"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$keystore_tool" --log-level warn create "$work/keystore" || exit 1
source_id=eavesdrop-probe-synthetic-ring-seed1
low=$((7400 + 250 * domain)); high=$((low + 249))

# One run: capture into $work/$name.pcap; the echo's JSON of rc/agents (decrypted, as a reader
# with credentials sees it) into $work/$name.jsonl. Extra arguments go to every program.
run() {
  local name=$1; shift
  tcpdump -i lo -n -U -w "$work/$name.pcap" "udp and portrange $low-$high" 2>"$work/$name.tcpdump.log" &
  local cap=$!
  for _ in $(seq 100); do grep -q "listening on" "$work/$name.tcpdump.log" && break; sleep 0.05; done
  "$graph" --domain "$domain" --log-level warn "$@" &
  local g=$!
  "$echo_tool" rc/agents --domain "$domain" --json --liveliness 0 --count 5 --timeout 60 "$@" >"$work/$name.jsonl" &
  local e=$!
  "$echo_tool" rc/graph --domain "$domain" --count 5 --timeout 60 "$@" >/dev/null &
  local e2=$!
  "$replay" --domain "$domain" --synthetic --agents 20 --duration 3 --rate 2 --loop --wait-subscribers 2 \
    --source-prefix eavesdrop-probe- --log-level warn "$@" &
  local r=$!
  wait $e; local rc_echo=$?
  wait $e2; local rc_graph_echo=$?
  kill -TERM $r $g; wait $r $g 2>/dev/null
  sleep 0.5
  kill -INT $cap; wait $cap 2>/dev/null
  echo "$name: echo of rc/agents $rc_echo, of rc/graph $rc_graph_echo, $(tcpdump -r "$work/$name.pcap" -n 2>/dev/null | wc -l) packets"
  [ $rc_echo -eq 0 ] && [ $rc_graph_echo -eq 0 ]
}

# "source_id found" and "coordinate found", each yes or no, for a capture and its echo.
search() {
  python3 - "$work/$1.pcap" "$work/$1.jsonl" "$source_id" <<'EOF'
import json, struct, sys
pcap = open(sys.argv[1], 'rb').read()
xs = [a['x_m'] for line in open(sys.argv[2]) if line.startswith('{') for a in json.loads(line).get('agents', [])]
if not xs:
    sys.exit('no agents echoed')
source = sys.argv[3].encode()
found = [x for x in xs[:50] if struct.pack('<d', x) in pcap]
print(f"source_id {'yes' if source in pcap else 'no'} coordinate {'yes' if found else 'no'} ({len(found)} of {min(len(xs), 50)} x_m found)")
EOF
}

fail=0
run plain || { echo "the unsecured run failed"; fail=1; }
run secured --keystore "$work/keystore" || { echo "the secured run failed"; fail=1; }
[ $fail -eq 0 ] || exit 1
plain=$(search plain) || exit 1
secured=$(search secured) || exit 1
echo "unsecured capture: $plain"
echo "secured capture:   $secured"
case "$plain" in "source_id yes coordinate yes"*) ;; *) echo "the search found nothing in plain text: it proves nothing"; fail=1 ;; esac
case "$secured" in "source_id no coordinate no"*) ;; *) echo "plain text on the wire under DDS Security"; fail=1 ;; esac
exit $fail
