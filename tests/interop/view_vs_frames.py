"""view_vs_frames.py SCENES.jsonl PAGE.json AGENTS.jsonl: roadcast-view's output against the frames.

SCENES: what Foxglove's client decoded (view_client.js); PAGE: what the page showed and drew
(view_page.js); AGENTS: the rc/agents frames roadcast-echo --json printed. Every scene and the
page's frames must be echoed frames, agent for agent at the same position (the same doubles); the
page must print the numbers of the frame it drew and have drawn each agent's box in its behavior's
colour where it says; every stage's health must be listed as running. A frame changed by 1e-9 m
must fail the comparison.
"""
import json
import sys

# The page's colours of the behavior labels (lib/view/scene_update.cc), as drawn opaque.
COLOURS = {"OVERSPEEDING": (230, 51, 38), "NEUTRAL": (140, 140, 140), "UNDERSPEEDING": (38, 102, 230), "UNKNOWN": (242, 242, 242)}
STAGES = {"roadcast-graph": 1, "roadcast-trajectory": 2, "roadcast-spectral": 1, "roadcast-behavior": 1}


def frames_of(path):
    frames = {}
    for line in open(path):
        f = json.loads(line)
        frames[(f["source_id"], str(f["sequence_number"]), str(f["stamp_ns"]))] = {a["id"]: (a["x_m"], a["y_m"]) for a in f["agents"]}
    return frames


def same_agents(shown, frame):
    return len(shown) == len(frame) and all(int(a["id"]) in frame and frame[int(a["id"])] == (a["x"], a["y"]) for a in shown)


def main():
    scenes = [json.loads(line) for line in open(sys.argv[1])]
    page = json.load(open(sys.argv[2]))
    frames = frames_of(sys.argv[3])
    problems = []

    complete = 0
    for s in scenes:
        key = (s["meta"]["source_id"], s["meta"]["sequence"], s["meta"]["stamp_ns"])
        if key not in frames:
            problems.append(f"scene {key} is no echoed frame")
            continue
        if not same_agents(s["agents"], frames[key]):
            problems.append(f"scene {key}: agents differ from the frame's")
        if int(s["meta"]["agents"]) != len(s["agents"]):
            problems.append(f"scene {key}: metadata says {s['meta']['agents']} agents, {len(s['agents'])} entities")
        if s["meta"]["forecast_shards"] == "2/2" and s["meta"]["labels"] == "yes" and s["meta"]["graph"] != "none":
            complete += 1
            if any(a["modes"] == 0 or a["ellipses"] != 3 for a in s["agents"]):
                problems.append(f"scene {key}: an agent without its modes or three ellipses")
    # A frame shows once every part its source sends is in; only the first frames may show without.
    if complete < len(scenes) - 3:
        problems.append(f"only {complete} of {len(scenes)} scenes had the graph, both forecast shards and the labels")

    for name in ("paused", "stepped"):
        p = page[name]
        d = p["drawn"]
        key = (d["source_id"], d["sequence"], d["stamp_ns"])
        if key not in frames:
            problems.append(f"page {name}: frame {key} is no echoed frame")
            continue
        if not same_agents(d["agents"], frames[key]):
            problems.append(f"page {name}: the agents drawn differ from the frame's")
        printed = p["printed"]
        if (printed["source"], printed["sequence"], printed["stamp"]) != key or printed["agents"] != str(len(frames[key])):
            problems.append(f"page {name}: prints {printed} for frame {key} of {len(frames[key])} agents")
        # Each box in its behavior's colour at its centre (one of the 3x3 pixels there, within 40
        # of each channel: a box drawn over another of another colour may hide a few).
        wrong = 0
        for a, patch in zip(d["agents"], p["pixels"]):
            want = COLOURS[a["behavior"]]
            pixels = [patch[i:i + 3] for i in range(0, len(patch), 4)]
            if not any(all(abs(px[c] - want[c]) <= 40 for c in range(3)) for px in pixels):
                wrong += 1
        if wrong > len(d["agents"]) // 20:
            problems.append(f"page {name}: {wrong} of {len(d['agents'])} boxes not drawn in their colour")
        rows = {}
        for r in p["health"]:
            rows.setdefault(r[0], []).append(r)
        for stage, n in STAGES.items():
            if len(rows.get(stage, [])) != n or any(r[2] != "RUNNING" for r in rows.get(stage, [])):
                problems.append(f"page {name}: health lists {rows.get(stage)} for {stage} ({n} expected, running)")
        if p["framesDrawn"] < 5:
            problems.append(f"page {name}: drew {p['framesDrawn']} frames")
    if page["stepped"]["drawn"]["sequence"] == page["paused"]["drawn"]["sequence"]:
        problems.append("Step did not show the next frame")
    if page["errors"]:
        problems.append(f"page errors: {page['errors']}")

    # The comparison can fail: one position moved by 1e-9 m.
    s = scenes[0]
    key = (s["meta"]["source_id"], s["meta"]["sequence"], s["meta"]["stamp_ns"])
    moved = [dict(a) for a in s["agents"]]
    moved[0]["x"] += 1e-9
    if key in frames and same_agents(moved, frames[key]):
        problems.append("a position moved by 1e-9 m still compares equal")

    for p in problems:
        print(p)
    print(f"{len(scenes)} scenes ({complete} with every part), page frames {page['paused']['drawn']['sequence']} and "
          f"{page['stepped']['drawn']['sequence']} of {len(page['paused']['drawn']['agents'])} agents: "
          f"{'FAIL' if problems else 'ok'}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
