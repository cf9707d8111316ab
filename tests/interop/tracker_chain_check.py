"""The chain from Autoware's tracker to RoadCast's PredictedObjects, decoded from a recording by ROS 2's
decoders: every TrackedObjects message sent has its rc/agents frame and its PredictedObjects of the
same stamp, and each predicted object is the tracker's object: its UUID, classification, shape and
existence probability as the tracker gave them, its pose where the tracker saw it, at least one
path. Then the same check must fail on a copy with one UUID byte changed, and on one without a
PredictedObjects of the middle.

Discovery is not symmetric: a reader may match the tracker's writer after the writer has matched it
and sent its first messages, which the reader then never sees (volatile, as Autoware's tracker
is). So the first STARTUP messages sent may be missing from the recording (while their
PredictedObjects are recorded), and a frame whose message the adapter missed is given up, never published under RoadCast's own ids: from the first
PredictedObjects on, every message has its PredictedObjects.

With --map MAP.osm (a lanelet2 map): every forecast of the trajectory worker is the map-based
method's, and every point of every predicted path lies within one of the map's lanelets (a polygon
of its two bounds). The map's nodes are placed by their local_x / local_y tags, or else, as
INTERACTION's maps, by UTM about latitude and longitude 0 (PROJ's, through Debian's pyproj).
With --recorded as well (a real recording, whose agents may be off the map, or not vehicles):
forecasts may also be constant velocity (the method's off the map), at least half of them
map-based. The paths held to the lanelets are those of the agents within a lanelet whose forecast
was the map-based method's (matched to the frame's agent by position), and a real map's lanelets
need not cover its whole road: NEAR_M and OUTSIDE_SHARE below say how far they may stray.
With --echo FILE (roadcast-echo --json on the tracker's topic): it printed the messages the
recording holds, each with the same objects.
Usage: tracker_chain_check.py RECORDING.json FRAMES [--map MAP.osm [--recorded]] [--echo FILE]"""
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
    utm = None
    for n in root.iter("node"):
        tags = {t.get("k"): t.get("v") for t in n.iter("tag")}
        if "local_x" in tags:
            nodes[n.get("id")] = (float(tags["local_x"]), float(tags["local_y"]))
            continue
        if utm is None:
            import pyproj  # only for a map in latitude and longitude
            projection = pyproj.Proj(proj="utm", zone=31, ellps="WGS84")  # the zone of longitude 0
            origin = projection(0.0, 0.0)
            utm = lambda lon, lat: tuple(a - b for a, b in zip(projection(lon, lat), origin))
        nodes[n.get("id")] = utm(float(n.get("lon")), float(n.get("lat")))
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


def distance_to(point, polygon):
    """From a point outside to the polygon's nearest edge."""
    best = math.inf
    for (x1, y1), (x2, y2) in zip(polygon, polygon[1:] + polygon[:1]):
        dx, dy = x2 - x1, y2 - y1
        length2 = dx * dx + dy * dy
        t = 0.0 if length2 == 0 else max(0.0, min(1.0, ((point[0] - x1) * dx + (point[1] - y1) * dy) / length2))
        best = min(best, math.dist(point, (x1 + t * dx, y1 + t * dy)))
    return best


def map_based_poses(frames, forecasts, polygons):
    """(stamp_ns, x, y) of each agent on the map (within a lanelet) whose forecast was the
    map-based method's."""
    method = {(int(f["stamp_ns"]), int(a["agent_id"])): a["method"] for f in forecasts for a in f["agents"]}
    return {(int(fr["stamp_ns"]), a["x_m"], a["y_m"]) for fr in frames for a in fr["agents"]
            if method.get((int(fr["stamp_ns"]), int(a["id"]))) == "map-based" and
            any(inside((a["x_m"], a["y_m"]), poly) for poly in polygons)}


# A real map's lanelets need not cover its road: INTERACTION's FT leaves slivers between its ring
# and its entries that cars drive across (docs/map-based.md). On a recording, a path point may
# lie outside them, no further than NEAR_M, and at most OUTSIDE_SHARE of them.
NEAR_M = 3.0
OUTSIDE_SHARE = 0.03


def check_on_map(objects, forecasts, polygons, held=None):
    """Every forecast the map-based method's, and every path point within a lanelet. With `held`
    (a recording: the poses of the agents on the map whose forecast was the map-based method's),
    only those agents' paths, held to the lanelets as NEAR_M and OUTSIDE_SHARE say."""
    problems = []
    methods = [a["method"] for f in forecasts for a in f["agents"]]
    map_based = methods.count("map-based")
    if held is None and (not forecasts or set(methods) != {"map-based"}):
        problems.append(f"{len(forecasts)} forecasts by {sorted(set(methods))}, not the map-based method alone")
    if held is not None and (map_based < len(methods) / 2 or any(m != "map-based" and not m.startswith("constant-velocity")
                                                                 for m in methods)):
        problems.append(f"{map_based} of {len(methods)} agents' forecasts map-based, the others by {sorted(set(methods))}")
    points = outside = 0
    farthest_m = 0.0
    for m in objects:
        stamp = ns(m["header"]["stamp"])
        for o in m["objects"]:
            position = o["kinematics"]["initial_pose_with_covariance"]["pose"]["position"]
            if held is not None and (stamp, position["x"], position["y"]) not in held:
                continue
            for path in o["kinematics"]["predicted_paths"]:
                for pose in path["path"]:
                    p = (pose["position"]["x"], pose["position"]["y"])
                    points += 1
                    if not any(inside(p, poly) for poly in polygons):
                        outside += 1
                        off_m = min(distance_to(p, poly) for poly in polygons)
                        farthest_m = max(farthest_m, off_m)
                        if (held is None or off_m > NEAR_M) and len(problems) < 3:
                            problems.append(f"{m['header']['stamp']}: path point {p} {off_m:.2f} m outside every lanelet")
    if points == 0 or (held is None and outside) or outside > OUTSIDE_SHARE * points or farthest_m > NEAR_M:
        problems.append(f"{outside} of {points} path points outside the map's lanelets, the farthest {farthest_m:.2f} m")
    print(f"map: {map_based} of {len(methods)} agents' forecasts map-based; {points} path points held to the lanelets, "
          f"{outside} outside, the farthest {farthest_m:.2f} m")
    return problems


def ns(t):
    return int(t["sec"]) * 1_000_000_000 + int(t["nanosec"])


def check(tracked, frames, objects, unrecorded):
    """Returns the problems found; `unrecorded` messages were sent before the first recorded."""
    problems = []
    predicted = {ns(m["header"]["stamp"]): m for m in objects}
    for stamp in predicted.keys() - tracked.keys():
        if unrecorded > 0 and tracked and stamp < min(tracked):
            continue  # of a message the recorder had not yet discovered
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
    parser.add_argument("--recorded", action="store_true", help="a real recording: agents may be off the map")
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
        held = map_based_poses([e["message"] for e in c[AGENTS]["decoded"]], forecasts, polygons) if args.recorded else None
        problems += check_on_map(objects, forecasts, polygons, held)
        shifted = copy.deepcopy(objects)
        for m in shifted:
            for o in m["objects"]:
                for path in o["kinematics"]["predicted_paths"]:
                    path["path"][-1]["position"]["y"] += 8.0 if held is None else 50.0  # past the test map's left edge at 7 m; off a road
        if not any("outside" in p for p in check_on_map(shifted, forecasts, polygons, held)):
            problems.append("paths moved off the road passed the lanelet check")
    middle = len(objects) // 2
    if objects and not check(tracked, frames, objects[:middle] + objects[middle + 1:], unrecorded):
        problems.append("a PredictedObjects lost after the first passed the check")
    for p in problems[:20]:
        print("FAILED:", p)
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
