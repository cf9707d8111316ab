# Sourced by the interop tests that check RoadCast's outputs with the npm clients: skips the test
# (exit 77) when tools/setup-deps.sh has not installed the package $needs_npm into tests/node, and
# makes the test's work folder, removed at exit (kept with KEEP_WORK=1) once the processes in
# `pids` are stopped. Needs $root; sets node_dir, work, pids and fail.
node_dir=$root/tests/node
if [ ! -d "$node_dir/node_modules/$needs_npm" ]; then
  echo "the npm readers are not installed: tools/setup-deps.sh puts them in tests/node/node_modules"
  exit 77
fi
work=$(mktemp -d)
pids=()
trap 'kill -TERM "${pids[@]}" 2>/dev/null; wait 2>/dev/null; [ -n "${KEEP_WORK:-}" ] || rm -rf "$work"' EXIT
fail=0
