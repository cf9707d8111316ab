#!/usr/bin/env bash
# The README's load test command: installs what is missing, builds the services, the replay, the
# load test and the benchmarks, and runs the shipped matrix (tools/loadtest/loadtest.pbtxt),
# writing REPORT.md, report.json and latency.svg beside this script (logs in logs/, not committed).
# About 20 minutes on 2 cores; extra arguments go to roadcast-loadtest (--help lists them).
#
#   ./tools/loadtest/run.sh [--out DIR] [--no-benchmarks] ...
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
# The training-speed yardstick: PyTorch, with OpenBLAS (without it PyTorch uses the reference BLAS).
"$root/tools/setup-deps.sh" python3-torch libopenblas0-pthread
"$root/tools/build.sh" roadcast-loadtest bench_graph bench_forecast bench_training
build="${ROADCAST_BUILD_DIR:-$root/build}"
cd "$root"
exec "$build/bin/roadcast-loadtest" --config tools/loadtest/loadtest.pbtxt --out tools/loadtest "$@"
