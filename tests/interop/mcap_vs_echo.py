#!/usr/bin/env python3
"""Compares the samples of a recording, as Foxglove's decoders read them (tests/node/mcap_check.js
--decode), with what roadcast-echo --json printed for the same samples: every sample echo printed
(of rc/status, while the recorder ran) must be in the recording and equal it field for field
(echo's rendering, tools/echo/sample_json.cc, applied to the decoded message; float32 fields
compared as float32, echo printing their shortest decimals). Prints one line per topic; exits 1
on any difference.
Usage: mcap_vs_echo.py CHECK.json ECHO.jsonl..."""
import json
import math
import struct
import sys

LABELS = {0: "OVERSPEEDING", 1: "NEUTRAL", 2: "UNDERSPEEDING"}
STATES = {0: "STARTING", 1: "RUNNING"}


class F32:
    """A float32 field: equal to echo's number when that number rounds to it as a float32."""

    def __init__(self, v):
        self.v = v


def nums(values):
    return [None if v is None or (isinstance(v, float) and math.isnan(v)) else v for v in values]


def header(m):
    return {"source_id": m["source_id"], "stamp_ns": int(m["stamp_ns"]), "sequence_number": int(m["sequence_number"])}


def agent_frame(m):
    out = header(m)
    out["agents"] = []
    for a in m["agents"]:
        ja = {"id": int(a["id"]), "class": a["agent_class"], "x_m": a["x_m"], "y_m": a["y_m"], "heading_rad": a["heading_rad"],
              "length_m": a["length_m"], "width_m": a["width_m"]}
        if a["has_velocity"]:
            ja["vx_mps"], ja["vy_mps"] = a["vx_mps"], a["vy_mps"]
        out["agents"].append(ja)
    return out


def traffic_graph(m):
    out = header(m)
    out.update({"mu_m": m["mu_m"], "agent_ids": [int(i) for i in m["agent_ids"]],
                "edges": [[e["row_i"], e["row_j"], e["weight"]] for e in m["edges"]], "component_of_row": m["component_of_row"],
                "component_count": m["component_count"], "k": m["k"]})
    for f in ("embedding", "component_eigenvalues", "theta", "theta_rate_distinct", "theta_rate_weighted", "degree"):
        out[f] = nums(m[f])
    return out


def spectrum_forecast(m):
    out = header(m)
    out.update({"method": m["method"], "step_ns": int(m["step_ns"]), "steps": m["steps"], "k": m["k"],
                "agent_ids": [int(i) for i in m["agent_ids"]], "agent_method": m["agent_method"],
                "embedding": nums(m["embedding"]), "theta_rate": nums(m["theta_rate"])})
    return out


def trajectory_forecast(m):
    out = header(m)
    out.update({"method": m["method"], "step_ns": int(m["step_ns"]), "shard_index": m["shard_index"], "shard_count": m["shard_count"]})
    out["agents"] = [{"agent_id": int(a["agent_id"]), "method": a["method"],
                      "modes": [{"probability": md["probability"], "mean_x_m": nums(md["mean_x_m"]), "mean_y_m": nums(md["mean_y_m"]),
                                 "sigma_x_m": [F32(v) for v in md["sigma_x_m"]], "sigma_y_m": [F32(v) for v in md["sigma_y_m"]],
                                 "rho": [F32(v) for v in md["rho"]], "steps_past_lanes": md["steps_past_lanes"]}
                                for md in a["modes"]]} for a in m["agents"]]
    return out


def behavior_forecast(m):
    out = header(m)
    out.update({"method": m["method"], "horizon_s": m["horizon_s"]})
    out["agents"] = [{"agent_id": int(a["agent_id"]), "label": LABELS.get(a["label"], "UNKNOWN"), "theta_rate": nums([a["theta_rate"]])[0]}
                     for a in m["agents"]]
    return out


def service_status(m):
    return {"service": m["service"], "instance": m["instance"], "stamp_ns": int(m["stamp_ns"]), "state": STATES.get(m["state"], "STOPPING"),
            "method": m["method"], "frames_in": int(m["frames_in"]), "frames_out": int(m["frames_out"]), "dropped": int(m["dropped"]),
            "rejected": {r["reason"]: int(r["count"]) for r in m["rejected"]}, "events": {e["event"]: int(e["count"]) for e in m["events"]},
            "sources": int(m["sources"]), "tracked_agents": int(m["tracked_agents"]), "processing_p50_us": m["processing_p50_us"],
            "processing_p99_us": m["processing_p99_us"]}


RENDER = {"agents": agent_frame, "graph": traffic_graph, "spectrum_forecast": spectrum_forecast,
          "trajectory_forecast": trajectory_forecast, "behavior": behavior_forecast, "status": service_status}


def key(name, sample):
    if name == "status":
        return (sample["service"], sample["instance"], sample["stamp_ns"])
    return (sample["source_id"], sample["sequence_number"], sample.get("shard_index", 0))


def differences(expected, actual, path="", out=None):
    """Where the decoded (expected, rendered) and the echoed (actual) differ."""
    out = [] if out is None else out
    if isinstance(expected, F32):
        if not isinstance(actual, (int, float)) or struct.unpack("<f", struct.pack("<f", actual))[0] != expected.v:
            out.append(f"{path}: recorded {expected.v}, echo {actual}")
    elif isinstance(expected, dict):
        if not isinstance(actual, dict) or set(expected) != set(actual):
            out.append(f"{path}: fields {sorted(expected)} recorded, {sorted(actual) if isinstance(actual, dict) else actual} echoed")
        else:
            for k in expected:
                differences(expected[k], actual[k], f"{path}.{k}", out)
    elif isinstance(expected, list):
        if not isinstance(actual, list) or len(expected) != len(actual):
            out.append(f"{path}: {len(expected)} items recorded, echo {actual if not isinstance(actual, list) else len(actual)}")
        else:
            for i, (e, a) in enumerate(zip(expected, actual)):
                differences(e, a, f"{path}[{i}]", out)
    elif expected != actual or type(expected) is bool and type(actual) is not bool:
        out.append(f"{path}: recorded {expected!r}, echo {actual!r}")
    return out


def main():
    check = json.load(open(sys.argv[1]))
    failed = False
    for echo_file in sys.argv[2:]:
        echoed = [json.loads(line) for line in open(echo_file) if line.strip()]
        echoed = [e for e in echoed if "event" not in e]  # liveliness lines
        if not echoed:
            print(f"{echo_file}: echo printed no sample")
            failed = True
            continue
        topic = echoed[0]["topic"]  # rc/<name>
        name = topic[len("rc/"):]
        channel = check["channels"].get(f"/roadcast/{name}") or check["channels"].get(topic)
        if channel is None or not channel.get("decoded"):
            print(f"{topic}: not in the recording, or not decoded")
            failed = True
            continue
        recorded = {}
        for d in channel["decoded"]:
            rendered = RENDER[name](d["message"])
            recorded[key(name, rendered)] = rendered
        missing, unequal = 0, []
        if name == "status":
            # Statuses come on their own period, also before the replay and after it: those echoed
            # while the recorder was not yet (or no longer) recording are not compared.
            first, last = min(k[2] for k in recorded), max(k[2] for k in recorded)
            echoed = [e for e in echoed if first <= e["stamp_ns"] <= last]
        for e in echoed:
            e = {k: v for k, v in e.items() if k not in ("topic", "age_ms")}
            r = recorded.get(key(name, e))
            if r is None:
                missing += 1
                continue
            unequal += differences(r, e)
        print(f"{topic}: {len(echoed)} echoed, {len(recorded)} recorded, {missing} echoed but not recorded, {len(unequal)} differences"
              + (f": {unequal[:3]}" if unequal else ""))
        failed |= missing > 0 or bool(unequal)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
