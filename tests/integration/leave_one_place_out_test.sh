#!/usr/bin/env bash
# tools/train/leave_one_place_out.sh as a user runs it, on recordings laid out as INTERACTION's (two
# locations of ten recordings each): a tiny stream 1 trained on the whole split, then one per
# location trained on the other; each held-out model scored on every recording of its location and
# beside the whole split's model on the split's test windows, and the table printed with a ratio
# for each location. Then roadcast-eval refusing the whole split's model where it may have trained.
set -u
source_dir=$1 build=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
mkdir -p "$dir/tracks/LOC_A" "$dir/tracks/LOC_B"
# Cars at 6 to 14 m/s, LOC_B's turning gently; 10 Hz, 8 s each.
python3 - "$dir/tracks" <<'PY'
import math, sys
root = sys.argv[1]
for place, turn in (("LOC_A", 0.0), ("LOC_B", 0.05)):
    for rec in range(10):
        with open(f"{root}/{place}/vehicle_tracks_{rec:03d}.csv", "w") as v:
            v.write("track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width\n")
            for car in range(3):
                speed, heading, x, y = 6 + 2 * car + 0.4 * rec, 0.0, 0.0, 4.0 * car
                for k in range(80):
                    v.write(f"{car + 1},{k + 1},{k * 100},car,{x:.3f},{y:.3f},{speed * math.cos(heading):.3f},"
                            f"{speed * math.sin(heading):.3f},{heading:.4f},4.5,1.8\n")
                    x, y, heading = x + 0.1 * speed * math.cos(heading), y + 0.1 * speed * math.sin(heading), heading + 0.1 * turn
PY
cat > "$dir/recipe.pbtxt" <<CFG
data { path: "$dir/tracks" observed_steps: 10 predicted_steps: 30 test_fraction: 0.3 }
schedule { steps: 40 warm_up_steps: 10 batch_size: 16 validate_every_steps: 20 }
stream1 { hidden_size: 8 }
CFG
cat > "$dir/eval.pbtxt" <<CFG
data { path: "$dir/tracks" observed_steps: 10 predicted_steps: 30 test_fraction: 0.3 }
CFG
cd "$source_dir" || exit 1
"$build/bin/roadcast-train" --config "$dir/recipe.pbtxt" --out "$dir/whole.rcmodel" --model-id whole 2>"$dir/whole.log" ||
  { echo "training on the whole split failed: $(tail -3 "$dir/whole.log")"; exit 1; }
tools/train/leave_one_place_out.sh --recipe "$dir/recipe.pbtxt" --eval "$dir/eval.pbtxt" --in-split "$dir/whole.rcmodel" \
  --out "$dir/lopo" --build "$build" >"$dir/table.md" 2>"$dir/run.log" || { echo "the script failed: $(tail -5 "$dir/run.log")"; fail=1; }
for place in LOC_A LOC_B; do
  row=$(grep "^| $place |" "$dir/table.md" | tail -n 1)  # the second table's
  [[ -n "$row" ]] || { echo "no row for $place"; cat "$dir/table.md"; fail=1; continue; }
  # The last cell is the ratio of minFDE_6, a number.
  [[ "$row" =~ \|\ [0-9]+\.[0-9]+\ \|$ ]] || { echo "no ratio for $place: $row"; fail=1; }
done
python3 - "$dir/lopo" <<'PY' || fail=1
import json, sys
out = sys.argv[1]
problems = []
for place in ("LOC_A", "LOC_B"):
    every = json.load(open(f"{out}/{place}.all.json"))
    if "held out" not in every["splitRule"]:
        problems.append(f"{place}: the split rule does not say so: {every['splitRule']}")
    tested = [s for s in every["splits"] if s["split"] == "test"]
    split = [s for s in json.load(open(f"{out}/split.json"))["splits"] if s.get("place") == place]
    # Every recording of the place against the split's share of them: 10 recordings of 3 cars, 9 windows each (every 5th of 41).
    if not tested or int(tested[0]["windows"]) != 10 * 3 * 9:
        problems.append(f"{place}: {tested[0]['windows'] if tested else 0} windows held out, not every recording's")
    if not split or int(split[0]["windows"]) >= 10 * 3 * 9:
        problems.append(f"{place}: the split's test side is not a part of the place")
    elif [m["method"] for m in split[0]["methods"] if m["kind"] == "learned"] != ["whole", "held-out-LOC_A", "held-out-LOC_B"]:
        problems.append(f"{place}: methods {[m['method'] for m in split[0]['methods']]}, the table reads them in --model's order")
for p in problems:
    print("FAILED:", p)
sys.exit(1 if problems else 0)
PY
# A second run trains nothing again.
tools/train/leave_one_place_out.sh --recipe "$dir/recipe.pbtxt" --eval "$dir/eval.pbtxt" --in-split "$dir/whole.rcmodel" \
  --out "$dir/lopo" --build "$build" LOC_A >/dev/null 2>"$dir/again.log" || { echo "the second run failed"; fail=1; }
! grep -q "training on the other places" "$dir/again.log" || { echo "a held-out model was trained again"; fail=1; }
if tools/train/leave_one_place_out.sh --recipe "$dir/recipe.pbtxt" --eval "$dir/eval.pbtxt" --in-split "$dir/whole.rcmodel" \
  --out "$dir/lopo" --build "$build" LOC_C >/dev/null 2>"$dir/unknown.log"; then
  echo "an unknown place was accepted"; fail=1
fi
grep -q "LOC_A, LOC_B" "$dir/unknown.log" || { echo "the refusal does not list the places: $(tail -2 "$dir/unknown.log")"; fail=1; }
# roadcast-eval refuses to score a model where it may have trained: the whole split's model on
# every recording of a place, or on another split's test side.
sed 's/test_fraction: 0.3/test_fraction: 0.3 test_per_place: true/' "$dir/eval.pbtxt" > "$dir/per-place.pbtxt"
for refused in "--config $dir/eval.pbtxt --held-out-place LOC_A|this evaluation scores every recording of LOC_A, and it trained on that place's training recordings" \
               "--config $dir/per-place.pbtxt|it was trained beside the test side of test fraction 0.3 by recording (seed 1), and this evaluation's is test fraction 0.3 of each place"; do
  read -ra flags <<< "${refused%%|*}"
  if "$build/bin/roadcast-eval" "${flags[@]}" --model "$dir/whole.rcmodel" >/dev/null 2>"$dir/leak.log"; then
    echo "roadcast-eval scored the whole split's model with ${refused%%|*}"; fail=1
  fi
  grep -qF "whole.rcmodel: ${refused#*|}" "$dir/leak.log" || { echo "not the refusal expected: $(tail -1 "$dir/leak.log")"; fail=1; }
done
exit $fail
