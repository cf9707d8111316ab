"""view_vs_frames.py SCENES.jsonl PAGE.json AGENTS.jsonl MAP.json: roadcast-view's output against the frames.

SCENES: what Foxglove's client decoded (view_client.js); PAGE: what the page showed and drew
(view_page.js); AGENTS: the rc/agents frames roadcast-echo --json printed; MAP: the map entity
Foxglove's client got on /roadcast/map. Every scene and the page's frames must be echoed frames,
agent for agent at the same position (the same doubles); the page must print the numbers of the
frame it drew and have drawn each agent's box in its behavior's colour where it says; every
stage's health must be listed as running, in a table inside the 1,280-pixel window with no cell
cut short. The map must be the tests' two lanes, drawn where its lane bound is and not 20 m off
it; the view must zoom about the pointer, pan by the drag, follow the agent clicked (at the
canvas's centre in the next frame, and after a zoom) and fit the agents again. A frame changed by
1e-9 m must fail the comparison.
"""
import math
import json
import sys

# The page's colours of the behavior labels (lib/view/scene_update.cc), as drawn opaque.
COLOURS = {"OVERSPEEDING": (230, 51, 38), "NEUTRAL": (140, 140, 140), "UNDERSPEEDING": (38, 102, 230), "UNKNOWN": (242, 242, 242)}
# The map's road bounds (lib/view/map_scene.cc; the canvas's own pixels, under its CSS background).
MAP_BOUND = tuple(round(c * 255) for c in (0.55, 0.58, 0.62))
ZOOM = math.exp(0.002 * 1500)  # view_page.js turns the wheel up by 1,500 px, then down by 200 while following
STAGES = {"roadcast-graph": 1, "roadcast-trajectory": 2, "roadcast-spectral": 1, "roadcast-behavior": 1}


def frames_of(path):
    frames = {}
    for line in open(path):
        f = json.loads(line)
        frames[(f["source_id"], str(f["sequence_number"]), str(f["stamp_ns"]))] = {a["id"]: (a["x_m"], a["y_m"]) for a in f["agents"]}
    return frames


def same_agents(shown, frame):
    return len(shown) == len(frame) and all(int(a["id"]) in frame and frame[int(a["id"])] == (a["x"], a["y"]) for a in shown)


def near(rgb, want, tolerance):
    pixels = [rgb[i:i + 3] for i in range(0, len(rgb), 4)]
    return any(all(abs(px[c] - want[c]) <= tolerance for c in range(3)) for px in pixels)


def view_problems(c, map_entity):
    """The map as sent and drawn, and the view worked by hand (view_page.js's workTheView)."""
    problems = []
    bounds = map_entity["lines"][0]["points"]
    segments = {((bounds[i]["x"], bounds[i]["y"]), (bounds[i + 1]["x"], bounds[i + 1]["y"])) for i in range(0, len(bounds), 2)}
    if ((0, 0), (50, 0)) not in segments:
        problems.append(f"the map's road bounds lack the lane bound y = 0 from x 0 to 50 m: {sorted(segments)}")
    if c["map"]["lanelets"] != "3" or c["map"]["lines"] != [len(l["points"]) for l in map_entity["lines"]]:
        problems.append(f"the page's map {c['map']} is not the one sent ({[len(l['points']) for l in map_entity['lines']]} points)")
    f, z = c["fitted"], c["zoomed"]
    if f["viewport"]["mode"] != "fit" or z["viewport"]["mode"] != "free":
        problems.append(f"modes {f['viewport']['mode']}, {z['viewport']['mode']}: fit, then free after the wheel")
    if abs(z["viewport"]["scale"] / f["viewport"]["scale"] - ZOOM) > 1e-6 * ZOOM:
        problems.append(f"the wheel zoomed by {z['viewport']['scale'] / f['viewport']['scale']}, not e^3")
    q = c["pointer"]
    if math.hypot(q["after"]["px"] - q["px"], q["after"]["py"] - q["py"]) > 0.5:
        problems.append(f"the map point under the pointer at {q['px']}, {q['py']} moved to {q['after']['px']}, {q['after']['py']}")
    if not near(z["rgb"], MAP_BOUND, 12):
        problems.append(f"zoomed in, the lane bound is not drawn at {z['px']}, {z['py']}: {z['rgb']} (want {MAP_BOUND})")
    if any(c["offMap"]["rgb"][3::4]):
        problems.append(f"20 m off the map something is drawn: {c['offMap']['rgb']}")
    p = c["panned"]
    if abs(p["px"] - z["px"] - 120) > 1 or abs(p["py"] - z["py"] - 60) > 1 or p["viewport"]["scale"] != z["viewport"]["scale"]:
        problems.append(f"a drag by 120, 60 px moved the map by {p['px'] - z['px']}, {p['py'] - z['py']}")
    if c["refitted"]["viewport"] != f["viewport"]:
        problems.append(f"Fit gave {c['refitted']['viewport']}, not {f['viewport']}")
    clicked = c["clicked"]
    nearest = min(clicked["agents"], key=lambda a: math.hypot(a["px"] - clicked["px"], a["py"] - clicked["py"]))
    v = c["following"]["viewport"]
    if v["mode"] != "follow" or v["follow"].rsplit("/", 1)[-1] != nearest["id"] or nearest["id"] not in c["following"]["followed"]:
        problems.append(f"a click on agent {nearest['id']} gave {v} ({c['following']['followed']})")
    for name, view, frame, scale in (("followedFrame", "followedView", "followedFrame", v["scale"]),
                                     ("followedZoomedFrame", "followedZoomedView", "followedZoomedFrame",
                                      v["scale"] * math.exp(-0.002 * 200))):
        fv = c[view]["viewport"]
        agent = [a for a in c[frame]["agents"] if a["id"] == nearest["id"]]
        if fv["mode"] != "follow" or abs(fv["scale"] - scale) > 1e-9 * scale:
            problems.append(f"{name}: {fv}, not following at {scale} px/m")
        elif not agent or math.hypot(agent[0]["px"] - fv["width"] / 2, agent[0]["py"] - fv["height"] / 2) > 0.5:
            problems.append(f"{name}: agent {nearest['id']} is not at the canvas's centre: {agent}")
        if c[frame]["sequence"] == c["clicked"].get("sequence"):
            problems.append(f"{name}: Step did not show the next frame")
    again = c["fittedAgain"]
    w, h = again["view"]["viewport"]["width"], again["view"]["viewport"]["height"]
    if again["view"]["viewport"]["mode"] != "fit" or any(not (0 <= a["px"] <= w and 0 <= a["py"] <= h) for a in again["drawn"]["agents"]):
        problems.append(f"Fit again: mode {again['view']['viewport']['mode']}, agents outside the {w} x {h} canvas")
    return problems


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
    for name in ("paused", "stepped"):
        t = page[name]["table"]
        if t["right"] > t["windowWidth"] or t["pageWidth"] > t["windowWidth"] or t["cut"]:
            problems.append(f"page {name}: the stages table does not fit the {t['windowWidth']}-pixel window: {t}")
    problems += view_problems(page["controls"], json.load(open(sys.argv[4])))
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
