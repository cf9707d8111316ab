#!/usr/bin/env bash
# roadcast-eval on recordings laid out as INTERACTION's: two locations, each with vehicle and
# pedestrian files of its recordings, and a folder of maps named after the locations. Vehicles are
# scored apart from pedestrians, pooled and at each location; the map-based method on vehicles only,
# each location with its own map and its spread fitted on the training vehicles; INTERACTION's
# challenge miss rate beside the others; a test location without its map refused with its name.
set -u
eval=$1 map=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
mkdir -p "$dir/tracks/LOC_A" "$dir/tracks/LOC_B" "$dir/maps"
cp "$map" "$dir/maps/LOC_A.osm"
cp "$map" "$dir/maps/LOC_B.osm"
# Cars along the map's lanes (y 1.75 and 5.25 m, x from 0 to 100 m) at 8 to 12 m/s, and walkers
# beside the road at 1.2 m/s; 10 Hz, 8 s each.
python3 - "$dir/tracks" <<'PY'
import sys
root = sys.argv[1]
for place in ("LOC_A", "LOC_B"):
    for rec in range(10):
        with open(f"{root}/{place}/vehicle_tracks_{rec:03d}.csv", "w") as v, open(f"{root}/{place}/pedestrian_tracks_{rec:03d}.csv", "w") as p:
            v.write("track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width\n")
            p.write("track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy\n")
            for k in range(80):
                t = k * 0.1
                for car in range(3):
                    speed = 8 + 2 * car + 0.1 * rec
                    y = 1.75 if car % 2 == 0 else 5.25
                    v.write(f"{car + 1},{k + 1},{k * 100},car,{speed * t:.3f},{y},{speed},0,0,4.5,1.8\n")
                p.write(f"P1,{k + 1},{k * 100},pedestrian/bicycle,{1.2 * t:.3f},9.0,1.2,0\n")
PY
cat > "$dir/eval.pbtxt" <<CFG
data { path: "$dir/tracks" observed_steps: 10 predicted_steps: 30 test_fraction: 0.5 }
map { path: "$dir/maps" projector { type: LOCAL } }
CFG
"$eval" --config "$dir/eval.pbtxt" --markdown "$dir/r.md" --json "$dir/r.json" >/dev/null 2>"$dir/eval.log" ||
  { echo "eval failed: $(tail -3 "$dir/eval.log")"; fail=1; }
for heading in "test · vehicles (" "test · vehicles · LOC_A" "test · vehicles · LOC_B" "test · pedestrians and cyclists ("; do
  grep -qF "### $heading" "$dir/r.md" || { echo "no section '$heading'"; fail=1; }
done
grep -q "map of LOC_A: .*maps/LOC_A.osm" "$dir/eval.log" || { echo "LOC_A's map not loaded"; fail=1; }
grep -qF "MR_6 (INTERACTION)" "$dir/r.md" || { echo "no challenge miss rate"; fail=1; }
grep -q "Map-based spread fitted on [0-9]* training windows of vehicles" "$dir/r.md" || { echo "the map-based spread was not fitted"; fail=1; }
python3 - "$dir/r.json" <<'PY' || fail=1
import json, sys
splits = {s["split"]: s for s in json.load(open(sys.argv[1]))["splits"]}
def methods(name):
    return [m["method"] for m in splits[name]["methods"]]
problems = []
vehicles = splits["test · vehicles"]
places = [s for n, s in splits.items() if n.startswith("test · vehicles · ")]
if int(vehicles["windows"]) != sum(int(s["windows"]) for s in places):
    problems.append(f"pooled {vehicles['windows']} windows, the places {[s['windows'] for s in places]}")
if not any(m.startswith("map-based") for m in methods("test · vehicles")):
    problems.append(f"no map-based method on vehicles: {methods('test · vehicles')}")
if any(m.startswith("map-based") for m in methods("test · pedestrians and cyclists")):
    problems.append("the map-based method scored on pedestrians")
for s in places:
    mb = [m for m in s["methods"] if m["method"].startswith("map-based")][0]
    cv = [m for m in s["methods"] if m["method"] == "constant-velocity-k1"][0]
    # On straight lanes at constant speed both are near exact: the lanes were found and followed.
    if not (mb["adeM"] < 0.5 and cv["adeM"] < 0.5):
        problems.append(f"{s['split']}: ADE map-based {mb['adeM']}, constant velocity {cv['adeM']}")
for p in problems:
    print("FAILED:", p)
sys.exit(1 if problems else 0)
PY
rm "$dir/maps/LOC_B.osm"
if "$eval" --config "$dir/eval.pbtxt" >/dev/null 2>"$dir/missing.log"; then
  echo "a location without its map was accepted"; fail=1
fi
grep -q "no map of place LOC_B" "$dir/missing.log" || { echo "the refusal does not name the place: $(tail -2 "$dir/missing.log")"; fail=1; }
exit $fail
