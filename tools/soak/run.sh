#!/usr/bin/env bash
# The soak, outside CI: 30 minutes of 270 agents at 10 Hz through the four services
# (roadcast-loadtest with tools/soak/soak.pbtxt), then its verdict against the hardening targets
# (RSS growth under 5 %, p99 drift under 20 %, nothing dropped) in tools/soak/REPORT.md, beside
# the load test's own report of the run (report.json, REPORT-loadtest.md; logs in logs/).
#
#   ./tools/soak/run.sh [--config FILE] ...   extra arguments go to roadcast-loadtest
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
"$root/tools/build.sh" roadcast-loadtest
build="${ROADCAST_BUILD_DIR:-$root/build}"
out="$root/tools/soak"
cd "$root"
# Relative to the root (cd above): the report records its command line, and no checkout's path.
"$build/bin/roadcast-loadtest" --config tools/soak/soak.pbtxt --no-benchmarks --out tools/soak/run "$@"
mv "$out/run/REPORT.md" "$out/REPORT-loadtest.md"
mv "$out/run/report.json" "$out/report.json"
python3 "$root/tools/soak/verdict.py" "$out/report.json" > "$out/REPORT.md"
cat "$out/REPORT.md"
