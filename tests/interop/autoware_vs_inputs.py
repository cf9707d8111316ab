"""roadcast-autoware's PredictedObjects, decoded from a recording by ROS 2's decoders, against the
recorded rc/agents frame and rc/trajectory_forecast shards of the same stamp: field for field what
the adapter is documented to publish (docs/autoware.md, "Autoware"). Then the same check on a copy with one
path position moved by 1 micrometre must fail. Then every sample roadcast-echo --json printed of
the topic must be in the recording and equal, field for field (float32 fields as float32). Prints
the adapter's added latency on the recorder's clock.
Usage: autoware_vs_inputs.py RECORDING.json FRAMES ECHO.jsonl"""
import copy
import json
import math
import struct
import sys

OBJECTS = "/perception/object_recognition/objects"
LABELS = {0: 1, 1: 2, 2: 6, 3: 7, 4: 0}  # roadcast Agent class -> Autoware ObjectClassification label
HEIGHTS = {0: 1.5, 1: 3.5, 2: 1.7, 3: 1.7, 4: 1.5}
CONSTANT_VELOCITY_HORIZON_S = 3.0  # AutowareAdapterConfig.constant_velocity_horizon_s's default


def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def ns(t):
    return int(t["sec"]) * 1_000_000_000 + int(t["nanosec"])


def yaw(q):
    return 2.0 * math.atan2(q["z"], q["w"]) if q["x"] == 0 and q["y"] == 0 else float("nan")


def angle_close(a, b, tol=1e-9):
    return abs(math.remainder(a - b, 2 * math.pi)) <= tol


def check(objects_msgs, frames, forecasts):
    """Returns the problems found."""
    problems = []
    for entry in objects_msgs:
        m = entry["message"]
        stamp = ns(m["header"]["stamp"])
        frame = frames.get(stamp)
        shards = forecasts.get(stamp, [])
        if m["header"]["frame_id"] != "map":
            problems.append(f"{stamp}: frame_id {m['header']['frame_id']!r}")
        if frame is None or not shards or len(shards) != shards[0]["shard_count"]:
            problems.append(f"{stamp}: PredictedObjects without its recorded frame and all its shards")
            continue
        modes = {a["agent_id"]: a["modes"] for s in shards for a in s["agents"]}
        step_ns = int(shards[0]["step_ns"])
        if len(m["objects"]) != len(frame["agents"]):
            problems.append(f"{stamp}: {len(m['objects'])} objects for {len(frame['agents'])} agents")
            continue
        for o, a in zip(m["objects"], frame["agents"]):
            where = f"{stamp} agent {a['id']}"
            uuid = bytes(o["object_id"]["uuid"])
            if int.from_bytes(uuid[8:], "big") != int(a["id"]):
                problems.append(f"{where}: uuid {uuid.hex()}")
            if [c["label"] for c in o["classification"]] != [LABELS[a["agent_class"]]]:
                problems.append(f"{where}: classification {o['classification']}")
            k = o["kinematics"]
            pose = k["initial_pose_with_covariance"]["pose"]
            if (pose["position"]["x"], pose["position"]["y"], pose["position"]["z"]) != (a["x_m"], a["y_m"], 0) or not angle_close(
                    yaw(pose["orientation"]), a["heading_rad"]):
                problems.append(f"{where}: pose {pose}")
            lin = k["initial_twist_with_covariance"]["twist"]["linear"]
            c, s = math.cos(a["heading_rad"]), math.sin(a["heading_rad"])
            vx, vy = (a["vx_mps"], a["vy_mps"]) if a["has_velocity"] else (0.0, 0.0)
            if abs(lin["x"] - (vx * c + vy * s)) > 1e-9 or abs(lin["y"] - (-vx * s + vy * c)) > 1e-9:
                problems.append(f"{where}: twist {lin} for velocity ({vx}, {vy})")
            dims = o["shape"]["dimensions"]
            if o["shape"]["type"] != 0 or (dims["x"], dims["y"], dims["z"]) != (a["length_m"], a["width_m"], HEIGHTS[a["agent_class"]]):
                problems.append(f"{where}: shape {o['shape']}")
            want = modes.get(a["id"], [])[:10]
            paths = k["predicted_paths"]
            if not want:
                problems += constant_velocity_problems(where, paths, a, step_ns)
                continue
            if len(paths) != len(want):
                problems.append(f"{where}: {len(paths)} paths for {len(want)} modes")
                continue
            for p, mode in zip(paths, want):
                if p["confidence"] != f32(mode["probability"]) or ns(p["time_step"]) != step_ns:
                    problems.append(f"{where}: path confidence {p['confidence']} / step {p['time_step']} for mode {mode['probability']}")
                pts = p["path"]
                steps = list(zip(mode["mean_x_m"], mode["mean_y_m"]))[:99]
                if len(pts) != len(steps) + 1 or pts[0]["position"] != pose["position"]:
                    problems.append(f"{where}: a path of {len(pts)} poses for {len(steps)} steps, or not from the pose now")
                    continue
                for i, (x, y) in enumerate(steps, start=1):
                    if (pts[i]["position"]["x"], pts[i]["position"]["y"]) != (x, y):
                        problems.append(f"{where}: path pose {i} at {pts[i]['position']}, the mode's mean at ({x}, {y})")
                        break
                    dx, dy = x - pts[i - 1]["position"]["x"], y - pts[i - 1]["position"]["y"]
                    heading = math.atan2(dy, dx) if math.hypot(dx, dy) >= 0.05 else yaw(pts[i - 1]["orientation"])
                    if not angle_close(yaw(pts[i]["orientation"]), heading):
                        problems.append(f"{where}: path pose {i} turned to {yaw(pts[i]['orientation'])}, its direction {heading}")
                        break
    return problems


def constant_velocity_problems(where, paths, a, step_ns):
    """An agent without a forecast has one path: on from its pose at its measured velocity (standing
    when unmeasured), at the frame's step, over the default horizon, turned to its heading."""
    if len(paths) != 1:
        return [f"{where}: {len(paths)} paths for an agent without a forecast, not one constant-velocity path"]
    p = paths[0]
    step_s = step_ns * 1e-9
    poses = min(round(CONSTANT_VELOCITY_HORIZON_S / step_s) + 1, 100)
    if p["confidence"] != 1.0 or ns(p["time_step"]) != step_ns or len(p["path"]) != poses:
        return [f"{where}: a constant-velocity path of {len(p['path'])} poses, confidence {p['confidence']}, step {p['time_step']}"]
    vx, vy = (a["vx_mps"], a["vy_mps"]) if a["has_velocity"] else (0.0, 0.0)
    for i, q in enumerate(p["path"]):
        x, y = a["x_m"] + vx * (i * step_s), a["y_m"] + vy * (i * step_s)
        if abs(q["position"]["x"] - x) > 1e-9 or abs(q["position"]["y"] - y) > 1e-9 or not angle_close(yaw(q["orientation"]), a["heading_rad"]):
            return [f"{where}: constant-velocity pose {i} at {q['position']}, not ({x}, {y}) heading {a['heading_rad']}"]
    return []


FLOAT32_FIELDS = {"existence_probability", "probability", "confidence"}


def same(echoed, decoded, key=""):
    """Whether roadcast-echo's JSON of a sample equals ROS 2's decoding of it."""
    if isinstance(echoed, dict):
        return isinstance(decoded, dict) and echoed.keys() == decoded.keys() and all(same(echoed[k], decoded[k], k) for k in echoed)
    if isinstance(echoed, list):
        return isinstance(decoded, list) and len(echoed) == len(decoded) and all(same(a, b, key) for a, b in zip(echoed, decoded))
    if key in FLOAT32_FIELDS:
        return f32(echoed) == f32(decoded)
    return echoed == decoded


def compare_echo(echo_path, objects):
    problems = []
    by_stamp = {ns(e["message"]["header"]["stamp"]): e["message"] for e in objects}
    echoed = [json.loads(line) for line in open(echo_path) if '"header"' in line]
    for e in echoed:
        e.pop("topic", None)
        e.pop("age_ms", None)
        m = by_stamp.get(ns(e["header"]["stamp"]))
        if m is None or not same(e, m):
            problems.append(f"echoed sample {e['header']['stamp']} {'not recorded' if m is None else 'differs from its recording'}")
    # The check itself: a confidence changed by one float32 step differs.
    if echoed and not problems:
        tampered = copy.deepcopy(echoed[-1])
        for o in tampered["objects"]:
            if o["kinematics"]["predicted_paths"]:
                o["kinematics"]["predicted_paths"][0]["confidence"] = f32(o["kinematics"]["predicted_paths"][0]["confidence"]) * (1 + 2**-20)
                break
        if same(tampered, by_stamp[ns(tampered["header"]["stamp"])]):
            problems.append("a confidence changed by 2^-20 passed the echo comparison")
    return len(echoed), problems


def main():
    d = json.load(open(sys.argv[1]))
    frames_sent = int(sys.argv[2])
    c = d["channels"]
    frames = {int(e["message"]["stamp_ns"]): e["message"] for e in c["/roadcast/agents"]["decoded"]}
    forecasts, last_shard_log = {}, {}
    for e in c["/roadcast/trajectory_forecast"]["decoded"]:
        stamp = int(e["message"]["stamp_ns"])
        forecasts.setdefault(stamp, []).append(e["message"])
        last_shard_log[stamp] = max(last_shard_log.get(stamp, 0), int(e["log_time"]))
    objects = c[OBJECTS]["decoded"]
    schema_ok = c[OBJECTS]["schema_name"] == "autoware_perception_msgs/msg/PredictedObjects" and c[OBJECTS]["schema_encoding"] == "ros2msg"
    print(f"{len(frames)} frames recorded of {frames_sent} sent, {sum(len(v) for v in forecasts.values())} forecast shards, "
          f"{len(objects)} PredictedObjects ({c[OBJECTS]['schema_name']})")
    n_objects = sum(len(e["message"]["objects"]) for e in objects)
    n_paths = sum(len(o["kinematics"]["predicted_paths"]) for e in objects for o in e["message"]["objects"])
    print(f"{n_objects} objects with {n_paths} predicted paths in all")
    problems = check(objects, frames, forecasts)
    if n_paths == 0:
        problems.append("no predicted paths at all")
    if len(objects) != frames_sent or len(frames) != frames_sent:
        problems.append(f"{len(objects)} PredictedObjects and {len(frames)} frames for {frames_sent} frames sent")
    if not schema_ok:
        problems.append("the recording does not name Autoware's type in ros2msg")
    # A path position moved by a micrometre is found.
    tampered = copy.deepcopy(objects)
    for e in tampered:
        for o in e["message"]["objects"]:
            for p in o["kinematics"]["predicted_paths"]:
                p["path"][3]["position"]["x"] += 1e-6
                break
            else:
                continue
            break
        else:
            continue
        break
    if not check(tampered, frames, forecasts):
        problems.append("a path position moved by 1e-6 m passed the check")
    added_ms = sorted((int(e["log_time"]) - last_shard_log[ns(e["message"]["header"]["stamp"])]) * 1e-6 for e in objects
                      if ns(e["message"]["header"]["stamp"]) in last_shard_log)
    if added_ms:
        print(f"added latency (recorder's clock, PredictedObjects less the last shard): median {added_ms[len(added_ms) // 2]:.2f} ms, "
              f"max {added_ms[-1]:.2f} ms over {len(added_ms)} frames")
    echoed, echo_problems = compare_echo(sys.argv[3], objects)
    print(f"{echoed} samples echoed by roadcast-echo --json, {echoed - len(echo_problems)} equal to their recording")
    problems += echo_problems
    if echoed < frames_sent * 3 // 4:
        problems.append(f"only {echoed} of {frames_sent} samples echoed")
    for p in problems[:20]:
        print("problem:", p)
    sys.exit(1 if problems else 0)


main()
