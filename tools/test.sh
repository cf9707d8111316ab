#!/usr/bin/env bash
# The README's test command: installs what is missing, configures, builds and runs every test,
# then every fuzz target briefly (tools/fuzz.sh; ROADCAST_FUZZ_SECONDS each, default 20; 0 skips).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/build.sh"
build="${ROADCAST_BUILD_DIR:-$root/build}"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
seconds="${ROADCAST_FUZZ_SECONDS:-20}"
if [ "$seconds" -gt 0 ]; then
  "$root/tools/fuzz.sh" --seconds "$seconds" --seed 1
fi
