# Sourced by the interop tests that check RoadCast's outputs with the npm clients: skips the test
# (exit 77) when tools/setup-deps.sh has not installed the package $needs_npm into tests/node, and
# makes the test's work folder, removed at exit (kept with KEEP_WORK=1) once the processes in
# `pids` are stopped. Needs $root; sets node_dir, work, pids and fail; view_port LOG prints the port a
# roadcast-view started with --port 0 logged (at most 10 s), or fails saying why; wait_matched LOG
# TOPIC COUNT waits (at most 20 s) until the program logging at info to LOG says its writer on
# TOPIC (native name) has matched COUNT readers, or fails saying which. A reader that has discovered
# a writer may not be matched by it yet, and misses what it writes until it is.
node_dir=$root/tests/node
if [ ! -d "$node_dir/node_modules/$needs_npm" ]; then
  echo "the npm readers are not installed: tools/setup-deps.sh puts them in tests/node/node_modules"
  exit 77
fi
work=$(mktemp -d)
pids=()
trap 'kill -TERM "${pids[@]}" 2>/dev/null; wait 2>/dev/null; [ -n "${KEEP_WORK:-}" ] || rm -rf "$work"' EXIT
fail=0

view_port() {
  local port
  for _ in $(seq 100); do
    sleep 0.1
    port=$(sed -n 's|.*http://127.0.0.1:\([0-9]*\)/.*|\1|p' "$1")
    [ -n "$port" ] && { echo "$port"; return 0; }
  done
  echo "roadcast-view did not start: $(cat "$1")" >&2
  return 1
}

wait_matched() {
  for _ in $(seq 200); do
    grep -q "$2: a reader matched, $3 matched now" "$1" && return 0
    sleep 0.1
  done
  echo "$1: the writer on $2 did not match $3 readers"
  return 1
}
