#!/usr/bin/env bash
# roadcast-loadtest as a user runs it, on a one-case matrix and the same case secured: it starts
# the four services and the replay, scores every output topic, measures the floor, writes the three
# report files and each case's frame timeline, and leaves no process of its own behind.
set -u
loadtest=$1 domain=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
cat > "$dir/small.pbtxt" <<'CFG'
agent_counts: [50] rates_hz: [10] synthetic_trajectory_workers: [1] secured_agent_counts: [50] lyft_path: ""
case_duration_s: 3 warmup_s: 2.5 floor_samples: 20 floor_rate_hz: 100
CFG
"$loadtest" --config "$dir/small.pbtxt" --out "$dir/out" --domain "$domain" --no-benchmarks 2>"$dir/run.log" \
  || { echo "the load test failed"; tail -30 "$dir/run.log"; fail=1; }
for f in REPORT.md report.json latency.svg; do [ -s "$dir/out/$f" ] || { echo "no $f"; fail=1; }; done
grep -q "load test" "$dir/run.log" || { echo "no progress shown"; fail=1; }
python3 - "$dir/out/report.json" <<'PY' || fail=1
import json, sys
r = json.load(open(sys.argv[1]))
assert [c["name"] for c in r["cases"]] == ["synthetic 50 agents @ 10 Hz", "synthetic 50 agents @ 10 Hz, secured"], r["cases"]
assert "secured cases: roadcast-secure-loopback.xml" in r["ddsProfile"], r["ddsProfile"]
for c in r["cases"]:
    assert c.get("completed"), (c["name"], c.get("note"))
    topics = {t["topic"]: t for t in c["topics"]}
    for name in ["rc/agents", "rc/graph", "rc/trajectory_forecast", "rc/spectrum_forecast", "rc/behavior"]:
        t = topics[name]
        assert int(t["expected"]) >= 25, (c["name"], name, t)
        assert int(t["received"]) >= 0.9 * int(t["expected"]), (c["name"], name, t)
        assert 0 < t["latency"]["p50Ms"] < 1000, (c["name"], name, t)
    services = {s["service"]: s for s in c["services"]}
    for name in ["roadcast-graph", "roadcast-trajectory", "roadcast-spectral", "roadcast-behavior", "roadcast-replay"]:
        assert services[name].get("peakRssMb", 0) > 1, (c["name"], name, services.get(name))
    assert int(services["roadcast-trajectory"]["framesOut"]) > 0
    floor = {f["topic"]: f for f in c["floor"]}
    assert floor["rc/trajectory_forecast"]["latency"]["samples"] == "20", (c["name"], floor)
assert r["trajectoryMethod"].startswith("stream1-synthetic"), r["trajectoryMethod"]
# Each case's frame timeline: a line per scored frame, as many whole frames per topic as the report
# counts, the forecast's median the report's p50.
import csv, math, os
for i, c in enumerate(r["cases"]):
    rows = list(csv.DictReader(open(os.path.join(os.path.dirname(sys.argv[1]), "logs", f"case{i + 1:02}-frames.csv"))))
    topics = {t["topic"]: t for t in c["topics"]}
    for name, t in topics.items():
        column = [float(row[name + "_ms"]) for row in rows if row[name + "_ms"]]
        assert len(column) == int(t["received"]), (c["name"], name, len(column), t["received"])
    forecast = sorted(float(row["rc/trajectory_forecast_ms"]) for row in rows if row["rc/trajectory_forecast_ms"])
    median = forecast[math.ceil(0.5 * len(forecast)) - 1]
    assert abs(median - topics["rc/trajectory_forecast"]["latency"]["p50Ms"]) < 0.002, (median, topics["rc/trajectory_forecast"])
PY
sleep 0.5
if pgrep -f -- "--domain $domain" >/dev/null; then echo "left running:"; pgrep -af -- "--domain $domain"; fail=1; fi
exit $fail
