#!/usr/bin/env bash
# The README's main command: builds if needed, then inspects the built-in synthetic traffic (or the
# dataset paths given) with roadcast-inspect. Extra arguments go to roadcast-inspect.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/build.sh" roadcast-inspect
build="${ROADCAST_BUILD_DIR:-$root/build}"
if [ $# -eq 0 ]; then
  set -- --synthetic
fi
exec "$build/tools/inspect/roadcast-inspect" "$@"
