#!/usr/bin/env bash
# roadcast-view against the web and hostile clients (tests/node/view_guard.js, with the ws
# package's WebSocket client): Host and Origin checked, one bounded reply per client message, a
# client that does not read closed, handshakes left pending counted against --max-clients. The view
# is alive afterwards and its stop line counts each refusal.
set -u
root=$1 view=$2
needs_npm=ws
. "$root/tests/interop/npm_client_test.sh"
"$view" --domain 75 --port 0 --max-clients 4 --max-buffered-mb 0.1 --log-level info > "$work/view.log" 2>&1 & view_pid=$!
pids+=($view_pid)
port=$(view_port "$work/view.log") || exit 1
node "$node_dir/view_guard.js" "$port" 4 || fail=1
kill -0 $view_pid 2>/dev/null || { echo "roadcast-view is gone: $(tail -c 600 "$work/view.log")"; exit 1; }
kill -TERM $view_pid; wait $view_pid
pids=()
stopped=$(grep "roadcast-view stopped" "$work/view.log")
echo "$stopped"
count() { echo "$stopped" | sed -n "s/.* \([0-9]*\) $1.*/\1/p"; }
[ "$(count 'refused (max clients)')" -ge 1 ] && [ "$(count 'forbidden (host or origin)')" -ge 3 ] &&
  [ "$(count 'closed (not reading)')" -ge 1 ] || { echo "the stop line does not count what was refused"; fail=1; }
exit $fail
