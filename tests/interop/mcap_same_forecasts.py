#!/usr/bin/env python3
"""A recording as a regression fixture: the forecasts of a second recording (the first's rc/agents
replayed with their recorded stamps through fresh services) equal the first's, message for message,
every decoded field exactly (keyed by source, stamp and shard: the services number their own
output). Usage: mcap_same_forecasts.py FIRST.json SECOND.json TOPIC... (mcap_check.js --decode outputs)."""
import json
import sys


def by_key(channel):
    out = {}
    for d in channel["decoded"]:
        m = dict(d["message"])
        m.pop("sequence_number", None)
        out[(m["source_id"], m["stamp_ns"], m.get("shard_index", 0))] = m
    return out


def main():
    first, second = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
    failed = False
    for topic in sys.argv[3:]:
        a, b = by_key(first["channels"][topic]), by_key(second["channels"][topic])
        common = set(a) & set(b)
        unequal = [k for k in common if a[k] != b[k]]
        missing, extra = sorted(set(a) - set(b)), sorted(set(b) - set(a))
        print(f"{topic}: {len(a)} forecasts recorded live, {len(b)} from the replayed recording, {len(common)} of the same frames, "
              f"{len(unequal)} different" + (f" (first: {sorted(unequal)[0]})" if unequal else "")
              + (f"; not replayed: {missing[:3]}" if missing else "") + (f"; only replayed: {extra[:3]}" if extra else ""))
        failed |= len(a) == 0 or set(a) != set(b) or bool(unequal)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
