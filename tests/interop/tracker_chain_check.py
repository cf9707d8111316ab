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
Usage: tracker_chain_check.py RECORDING.json FRAMES"""
import copy
import json
import sys

TRACKED = "/perception/object_recognition/tracking/objects"
AGENTS = "/roadcast/agents"
OBJECTS = "/perception/object_recognition/objects"
STARTUP = 3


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
    d = json.load(open(sys.argv[1]))
    frames_sent = int(sys.argv[2])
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
    middle = len(objects) // 2
    if objects and not check(tracked, frames, objects[:middle] + objects[middle + 1:], unrecorded):
        problems.append("a PredictedObjects lost after the first passed the check")
    for p in problems[:20]:
        print("FAILED:", p)
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
