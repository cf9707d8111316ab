"""The chain from Autoware's tracker to RoadCast's PredictedObjects, decoded from a recording by ROS 2's
decoders: every TrackedObjects message sent has its rc/agents frame and its PredictedObjects of the
same stamp, and each predicted object is the tracker's object: its UUID, classification, shape and
existence probability as the tracker gave them, its pose where the tracker saw it, at least one
path. Then the same check must fail on a copy with one UUID byte changed, and on one without a
PredictedObjects of the middle.

Discovery is not symmetric: a reader may match the tracker's writer after the writer has matched it
and sent its first messages, which the reader then never sees (volatile, as Autoware's tracker
is). So the first STARTUP messages sent may be missing from the recording, and a frame whose
message the adapter missed is given up, never published under RoadCast's own ids: from the first
PredictedObjects on, every message has its PredictedObjects.

With --map MAP.osm (a lanelet2 map with local_x / local_y tags): every forecast of the trajectory
worker is the map-based method's, and every point of every predicted path lies within one of the
map's lanelets (a polygon of its two bounds).
With --echo FILE (roadcast-echo --json on the tracker's topic): it printed the messages the
recording holds, each with the same objects.
Usage: tracker_chain_check.py RECORDING.json FRAMES [--map MAP.osm] [--echo FILE]"""
import argparse
import copy
import json
import math
import sys
import xml.etree.ElementTree as ET

TRACKED = "/perception/object_recognition/tracking/objects"
AGENTS = "/roadcast/agents"
OBJECTS = "/perception/object_recognition/objects"
FORECASTS = "/roadcast/trajectory_forecast"
STARTUP = 3


def lanelet_polygons(path):
    """Each lanelet's outline: its left bound, then its right bound back (either way it is drawn)."""
    root = ET.parse(path).getroot()
    nodes = {}
    for n in root.iter("node"):
        tags = {t.get("k"): t.get("v") for t in n.iter("tag")}
        nodes[n.get("id")] = (float(tags["local_x"]), float(tags["local_y"]))
    ways = {w.get("id"): [nodes[nd.get("ref")] for nd in w.iter("nd")] for w in root.iter("way")}
    polygons = []
    for r in root.iter("relation"):
        if {t.get("k"): t.get("v") for t in r.iter("tag")}.get("type") != "lanelet":
            continue
        bounds = {m.get("role"): ways[m.get("ref")] for m in r.iter("member") if m.get("type") == "way"}
        left, right = bounds["left"], bounds["right"]
        aligned = math.dist(left[-1], right[-1]) < math.dist(left[-1], right[0])
        polygons.append(left + (right[::-1] if aligned else right))
    return polygons


def inside(point, polygon, slack_m=1e-6):
    """Even-odd rule, with points on an edge counted in."""
    x, y = point
    crossings = False
    for (x1, y1), (x2, y2) in zip(polygon, polygon[1:] + polygon[:1]):
        seg = math.dist((x1, y1), (x2, y2))
        if seg > 0 and abs((x2 - x1) * (y - y1) - (y2 - y1) * (x - x1)) / seg < slack_m and \
                min(x1, x2) - slack_m <= x <= max(x1, x2) + slack_m and min(y1, y2) - slack_m <= y <= max(y1, y2) + slack_m:
            return True
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            crossings = not crossings
    return crossings


def check_on_map(objects, forecasts, polygons):
    """Every forecast the map-based method's; every path point within a lanelet."""
    problems = []
    methods = {a["method"] for f in forecasts for a in f["agents"]}
    if not forecasts or methods != {"map-based"}:
        problems.append(f"{len(forecasts)} forecasts by {sorted(methods)}, not the map-based method alone")
    points = outside = 0
    for m in objects:
        for o in m["objects"]:
            for path in o["kinematics"]["predicted_paths"]:
                for pose in path["path"]:
                    p = (pose["position"]["x"], pose["position"]["y"])
                    points += 1
                    if not any(inside(p, poly) for poly in polygons):
                        outside += 1
                        if outside <= 3:
                            problems.append(f"{m['header']['stamp']}: path point {p} outside every lanelet")
    if points == 0 or outside:
        problems.append(f"{outside} of {points} path points outside the map's lanelets")
    return problems


def ns(t):
    return int(t["sec"]) * 1_000_000_000 + int(t["nanosec"])


def check(tracked, frames, objects, unrecorded):
    """Returns the problems found; `unrecorded` messages were sent before the first recorded."""
    problems = []
    predicted = {ns(m["header"]["stamp"]): m for m in objects}
    for stamp in predicted.keys() - tracked.keys():
        problems.append(f"{stamp}: PredictedObjects for no recorded message of the tracker")
    started = False
    for index, stamp in enumerate(sorted(tracked), start=unrecorded):
        t = tracked[stamp]
        p = predicted.get(stamp)
        if p is None and not started and index < STARTUP:
            continue
        started = True
        if stamp not in frames:
            problems.append(f"{stamp}: no rc/agents frame for the tracker's message")
        if p is None:
            problems.append(f"{stamp}: no PredictedObjects for the tracker's message")
            continue
        if p["header"]["frame_id"] != t["header"]["frame_id"]:
            problems.append(f"{stamp}: frame_id {p['header']['frame_id']!r}, the tracker's {t['header']['frame_id']!r}")
        by_uuid = {bytes(o["object_id"]["uuid"]): o for o in t["objects"]}
        seen = set()
        for o in p["objects"]:
            uuid = bytes(o["object_id"]["uuid"])
            src = by_uuid.get(uuid)
            if src is None:
                problems.append(f"{stamp}: object {uuid.hex()} is none of the tracker's")
                continue
            seen.add(uuid)
            where = f"{stamp} object {uuid.hex()}"
            for field in ("classification", "shape", "existence_probability"):
                if o[field] != src[field]:
                    problems.append(f"{where}: {field} {o[field]}, the tracker's {src[field]}")
            position = o["kinematics"]["initial_pose_with_covariance"]["pose"]["position"]
            tracked_position = src["kinematics"]["pose_with_covariance"]["pose"]["position"]
            if (position["x"], position["y"]) != (tracked_position["x"], tracked_position["y"]):
                problems.append(f"{where}: at {position}, the tracker's {tracked_position}")
            if not o["kinematics"]["predicted_paths"]:
                problems.append(f"{where}: no predicted path")
        if seen != set(by_uuid):
            problems.append(f"{stamp}: {len(by_uuid) - len(seen)} of the tracker's {len(by_uuid)} objects not predicted")
    return problems


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("recording")
    parser.add_argument("frames", type=int)
    parser.add_argument("--map")
    parser.add_argument("--echo", help="roadcast-echo --json's lines of the tracker's topic")
    args = parser.parse_args()
    d = json.load(open(args.recording))
    frames_sent = args.frames
    map_path = args.map
    c = d["channels"]
    tracked = {ns(e["message"]["header"]["stamp"]): e["message"] for e in c[TRACKED]["decoded"]}
    frames = {int(e["message"]["stamp_ns"]) for e in c[AGENTS]["decoded"]}
    objects = [e["message"] for e in c[OBJECTS]["decoded"]]
    n_objects = sum(len(m["objects"]) for m in objects)
    print(f"{len(tracked)} TrackedObjects of {frames_sent} sent, {len(frames)} frames, {len(objects)} PredictedObjects "
          f"({n_objects} objects, {c[TRACKED]['schema_name']})")
    unrecorded = frames_sent - len(tracked)
    problems = check(tracked, frames, objects, unrecorded)
    if frames_sent <= STARTUP or not 0 <= unrecorded <= STARTUP or len(objects) < frames_sent - STARTUP:
        problems.append(f"{len(tracked)} TrackedObjects and {len(objects)} PredictedObjects recorded for {frames_sent} sent "
                        f"(only the first {STARTUP} may be lost in discovery)")
    if c[TRACKED]["schema_name"] != "autoware_perception_msgs/msg/TrackedObjects" or c[TRACKED]["schema_encoding"] != "ros2msg":
        problems.append("the recording does not name Autoware's TrackedObjects in ros2msg")
    tampered = copy.deepcopy(objects)
    for m in tampered:
        if m["objects"]:
            m["objects"][0]["object_id"]["uuid"][15] ^= 1
            break
    if not check(tracked, frames, tampered, unrecorded):
        problems.append("a UUID with one bit changed passed the check")
    if args.echo:
        echoed = [json.loads(line) for line in open(args.echo) if line.startswith("{")]
        by_stamp = {ns(e["header"]["stamp"]): e for e in echoed if "header" in e}
        same = sum(1 for stamp, t in tracked.items() if stamp in by_stamp and
                   [o["object_id"]["uuid"] for o in by_stamp[stamp]["objects"]] == [o["object_id"]["uuid"] for o in t["objects"]])
        if same < len(tracked) - STARTUP:
            problems.append(f"roadcast-echo printed {same} of the {len(tracked)} recorded TrackedObjects as ROS 2's decoders read them")
    if map_path:
        polygons = lanelet_polygons(map_path)
        forecasts = [e["message"] for e in c[FORECASTS]["decoded"]]
        problems += check_on_map(objects, forecasts, polygons)
        shifted = copy.deepcopy(objects)
        for m in shifted:
            for o in m["objects"]:
                for path in o["kinematics"]["predicted_paths"]:
                    path["path"][-1]["position"]["y"] += 8.0  # past the test map's left edge at 7 m
        if not any("outside" in p for p in check_on_map(shifted, forecasts, polygons)):
            problems.append("paths moved off the road passed the lanelet check")
    middle = len(objects) // 2
    if objects and not check(tracked, frames, objects[:middle] + objects[middle + 1:], unrecorded):
        problems.append("a PredictedObjects lost after the first passed the check")
    for p in problems[:20]:
        print("FAILED:", p)
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
