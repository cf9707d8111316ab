#!/usr/bin/env bash
# deploy/demo.sh on an existing build: live forecasts from both output topics, the status of all
# four stages, and no process left behind.
set -u
root=$1 build=$2
out=$(ROADCAST_SKIP_BUILD=1 ROADCAST_BUILD_DIR="$build" ROADCAST_DEMO_DOMAIN=71 timeout 90 "$root/deploy/demo.sh" --duration 5 2>&1)
rc=$?
echo "$out" | tail -8
fail=0
[ $rc -eq 0 ] || { echo "demo exited $rc"; fail=1; }
echo "$out" | grep -q "^rc/trajectory_forecast source synthetic-ring-seed1 .* agents 120" || { echo "no trajectory forecasts"; fail=1; }
echo "$out" | grep -q "^rc/behavior source synthetic-ring-seed1 .* agents 120" || { echo "no behavior forecasts"; fail=1; }
for s in graph trajectory spectral behavior; do
  echo "$out" | grep -q "^rc/status roadcast-$s .* RUNNING" || { echo "no status of roadcast-$s"; fail=1; }
done
sleep 0.5
if pgrep -f -- "--domain 71" >/dev/null; then echo "processes left behind:"; pgrep -fa -- "--domain 71"; fail=1; fi
exit $fail
