#!/usr/bin/env bash
# deploy/demo.sh on an existing build, on DOMAIN with any further demo flags (--secure, --view):
# live forecasts from both output topics, the status of all four stages (the trajectory stage's
# method stream 1 on the synthetic road's lanes), with --view the page
# served and frames shown, and no process left behind.
set -u
root=$1 build=$2 domain=$3
shift 3
out=$(ROADCAST_SKIP_BUILD=1 ROADCAST_VIEW_PORT=0 ROADCAST_BUILD_DIR="$build" ROADCAST_DEMO_DOMAIN=$domain timeout 90 "$root/deploy/demo.sh" --duration 5 "$@" 2>&1)
rc=$?
echo "$out" | tail -8
fail=0
[ $rc -eq 0 ] || { echo "demo exited $rc"; fail=1; }
echo "$out" | grep -q "^rc/trajectory_forecast source synthetic-ring-seed1 .* agents 120" || { echo "no trajectory forecasts"; fail=1; }
echo "$out" | grep -q "^rc/behavior source synthetic-ring-seed1 .* agents 120" || { echo "no behavior forecasts"; fail=1; }
for s in graph trajectory spectral behavior; do
  echo "$out" | grep -q "^rc/status roadcast-$s .* RUNNING" || { echo "no status of roadcast-$s"; fail=1; }
done
# On the synthetic default, stream 1 reads the synthetic road's lanes.
echo "$out" | grep -q "^rc/status roadcast-trajectory .* RUNNING method stream1-lanes-synthetic-k6 on the map's lanes" ||
  { echo "roadcast-trajectory does not serve the lanes model on the synthetic road's map"; fail=1; }
if [[ " $* " == *" --view "* ]]; then
  echo "$out" | grep -q "^demo: live view at http://127.0.0.1:[0-9]*/" || { echo "the demo did not say where the view is"; fail=1; }
  shown=$(echo "$out" | sed -n 's/^demo: roadcast-view stopped: \([0-9]*\) frames shown.*/\1/p')
  [ "${shown:-0}" -gt 10 ] || { echo "the view showed ${shown:-no} frames"; fail=1; }
fi
if [[ " $* " == *" --secure "* ]]; then
  echo "$out" | grep -q "under DDS Security" || { echo "the demo did not say it ran secured"; fail=1; }
fi
sleep 0.5
if pgrep -f -- "--domain $domain" >/dev/null; then echo "processes left behind:"; pgrep -fa -- "--domain $domain"; fail=1; fi
exit $fail
