#!/usr/bin/env python3
"""The soak's verdict from the load test's report.json: per topic, the p99 latency of the first
and second half of the run and its drift; per service, RSS after the warm-up and at the end; the
frames that did not arrive and the services' drops. Markdown on stdout."""
import json
import sys

RSS_GROWTH_MAX = 0.05
P99_DRIFT_MAX = 0.20

report = json.load(open(sys.argv[1]))
case = report["cases"][0]
ok = True
lines = ["# Soak report", "",
         f"`./tools/soak/run.sh` on {report.get('machine', 'this machine')}, started {report.get('startedUtc', '?')} UTC: "
         f"{case.get('name', '')}, {case.get('framesSent', 0)} frames sent at {case.get('sendRateHz', 0):.2f} Hz; "
         f"{'completed' if case.get('completed') else 'NOT completed: ' + case.get('note', '')}.", "",
         "| topic | frames | missing | p99 first half (ms) | p99 second half (ms) | drift | met |",
         "|---|---|---|---|---|---|---|"]
for t in case.get("topics", []):
    first, second = t.get("firstHalfP99Ms", 0.0), t.get("secondHalfP99Ms", 0.0)
    drift = (second - first) / first if first > 0 else 0.0
    missing = int(t.get("missing", 0))
    met = drift < P99_DRIFT_MAX and missing == 0
    ok &= met
    lines.append(f"| {t['topic']} | {t.get('expected', 0)} | {missing} | {first:.1f} | {second:.1f} | "
                 f"{100 * drift:+.1f} % | {'yes' if met else '**no**'} |")
lines += ["", "| service | RSS after warm-up (MB) | growth (MB) | growth | dropped | met |", "|---|---|---|---|---|---|"]
for s in case.get("services", []):
    start, grown = s.get("rssAfterWarmupMb", 0.0), s.get("rssGrowthMb", 0.0)
    growth = grown / start if start > 0 else 0.0
    dropped = int(s.get("dropped", 0))
    met = growth < RSS_GROWTH_MAX and dropped == 0
    ok &= met
    lines.append(f"| {s['service']} | {start:.1f} | {grown:+.2f} | {100 * growth:+.2f} % | {dropped} | "
                 f"{'yes' if met else '**no**'} |")
lines += ["", f"Targets: RSS growth under {100 * RSS_GROWTH_MAX:.0f} %, p99 drift under {100 * P99_DRIFT_MAX:.0f} %, "
          f"nothing missing or dropped: **{'met' if ok else 'not met'}**."]
print("\n".join(lines))
