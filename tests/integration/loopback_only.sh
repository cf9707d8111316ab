#!/usr/bin/env bash
# The graph service, a replay and an echo on their default DDS profile (run under
# outside_loopback_guard.sh, which fails on any packet outside loopback).
set -u
graph=$1 replay=$2 echo_tool=$3 domain=$4
"$graph" --domain "$domain" --log-level warn &
gpid=$!
"$echo_tool" rc/graph --domain "$domain" --count 20 --timeout 60 > /dev/null &
epid=$!
# In a loop until the echo has its samples (it may match the service after the replay does).
"$replay" --domain "$domain" --synthetic --agents 30 --duration 3 --rate 5 --loop --wait-subscribers 1 --log-level warn &
rpid=$!
wait $epid; rc_echo=$?
kill -TERM $rpid; wait $rpid; rc_replay=$?
kill -TERM $gpid; wait $gpid; rc_graph=$?
echo "replay $rc_replay, echo $rc_echo, graph $rc_graph"
[ $rc_replay -eq 0 ] && [ $rc_echo -eq 0 ] && [ $rc_graph -eq 0 ]
