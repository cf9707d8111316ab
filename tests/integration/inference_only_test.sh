#!/usr/bin/env bash
# The services link inference only. CLOSURE (services/link_closure.txt in the build tree, written
# at configure) lists the RoadCast libraries each service links, directly or through another:
# none may be training (roadcast_train), the readers and the simulator (roadcast_data), the
# evaluation, the offline reports or k-means (roadcast_eval, _offline, _inspect, _cluster). And no
# function of those namespaces may be in a service's executable; REFERENCE, a program that has
# them (roadcast-train), shows the look-up finds them where they are.
#   inference_only_test.sh CLOSURE REFERENCE SERVICE...
set -u
closure=$1 reference=$2; shift 2
fail=0
forbidden='roadcast_(train|data|eval|offline|inspect|cluster)$'
while read -r service libraries; do
  bad=$(tr ' ' '\n' <<<"$libraries" | grep -E "$forbidden" | tr '\n' ' ')
  echo "$service links $(wc -w <<<"$libraries") RoadCast libraries${bad:+, among them $bad}"
  [ -z "$bad" ] || fail=1
done <"$closure"
[ -s "$closure" ] || { echo "FAILED: $closure lists no service"; fail=1; }

pattern='roadcast::(train|data|eval|offline|inspect|cluster)::'
defined() { nm -C --defined-only "$1" | grep -cE "$pattern"; }
n=$(defined "$reference")
echo "$(basename "$reference"): $n functions of training, readers, simulator, evaluation or reports"
[ "$n" -gt 0 ] || { echo "FAILED: the look-up found none in $(basename "$reference"), which has them"; fail=1; }
for service in "$@"; do
  n=$(defined "$service")
  echo "$(basename "$service"): $n"
  if [ "$n" -ne 0 ]; then nm -C --defined-only "$service" | grep -E "$pattern" | head -5; fail=1; fi
done
exit $fail
