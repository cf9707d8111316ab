#!/bin/bash
# Leave one place out: for each place, trains a stream 1 model on the other places (data.held_out_place,
# proto/dataset_selection.proto) and scores it with roadcast-eval on every recording of the place it
# never saw (the held-out test side). Then scores every held-out model once more, all in one run, on
# the split's test side beside a model trained on every place (--in-split), so that each is compared
# with it on the very same windows of its place.
# Then prints two Markdown tables: every recording of each place, the baselines beside; and the
# split's test recordings of each place, both models and the ratio of their minFDE_6. Progress on stderr.
#
#   tools/train/leave_one_place_out.sh --recipe R --eval E --in-split M --out DIR [--build B] [PLACE ...]
#
# R: a roadcast-train recipe; E: the roadcast-eval config of the same data (its maps for a model
# with lanes); M: the model of recipe R trained on the whole split; no PLACE: every folder of E's
# data path. A place whose model is in DIR already is not trained again. Run from the repo root.
set -euo pipefail

usage() { sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit "${1:-0}"; }
recipe="" eval_config="" in_split="" out="" build="build"
places=()
while (($#)); do
  case "$1" in
    --recipe) recipe="$2"; shift 2 ;;
    --eval) eval_config="$2"; shift 2 ;;
    --in-split) in_split="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    -h|--help) usage ;;
    -*) echo "unknown option $1" >&2; usage 2 ;;
    *) places+=("$1"); shift ;;
  esac
done
for need in recipe eval_config in_split out; do
  [[ -n "${!need}" ]] || { echo "--${need//_config/} is required" >&2; usage 2; }
done
for f in "$recipe" "$eval_config" "$in_split" "$build/bin/roadcast-train" "$build/bin/roadcast-eval"; do
  [[ -e "$f" ]] || { echo "$f: no such file" >&2; exit 2; }
done
if ((${#places[@]} == 0)); then
  data=$(grep -v '^ *#' "$eval_config" | grep -o 'path: "[^"]*"' | head -n 1 | sed 's/path: "\(.*\)"/\1/')
  [[ -d "$data" ]] || { echo "$eval_config: its data path '$data' is not a folder here; name the places" >&2; exit 2; }
  mapfile -t places < <(find "$data" -mindepth 1 -maxdepth 1 -type d -printf '%f\n' | sort)
fi
mkdir -p "$out"

for place in "${places[@]}"; do
  model="$out/$place.rcmodel"
  if [[ ! -e "$model" ]]; then
    echo "== $place: training on the other places ($out/$place.train.log)" >&2
    "$build/bin/roadcast-train" --config "$recipe" --held-out-place "$place" --out "$model" --model-id "held-out-$place" \
      >"$out/$place.train.log" 2>&1 || { tail -n 5 "$out/$place.train.log" >&2; exit 1; }
  fi
  echo "== $place: scoring" >&2
  "$build/bin/roadcast-eval" --config "$eval_config" --held-out-place "$place" --model "$model" --json "$out/$place.all.json" \
    >"$out/$place.all.log" 2>&1 || { tail -n 5 "$out/$place.all.log" >&2; exit 1; }
done

echo "== every held-out model on the split's test side" >&2
models=(--model "$in_split")
for place in "${places[@]}"; do models+=(--model "$out/$place.rcmodel"); done
"$build/bin/roadcast-eval" --config "$eval_config" "${models[@]}" --json "$out/split.json" \
  >"$out/split.log" 2>&1 || { tail -n 5 "$out/split.log" >&2; exit 1; }

python3 - "$out" "${places[@]}" <<'EOF'
import json, sys

out, places = sys.argv[1], sys.argv[2:]

def vehicles_at(path, place):
    """The split score of vehicles at the place, or pooled when the report has a single place."""
    splits = [s for s in json.load(open(path)).get("splits", []) if s.get("roadUsers", "vehicles") == "vehicles"
              and s.get("split", "").startswith("test") and "irregular" not in s.get("split", "")]
    at = [s for s in splits if s.get("place") == place] or [s for s in splits if not s.get("place")]
    return at[0] if at else None

def k6(m):
    return next((t for t in m.get("topK", []) if t.get("k") == 6), {})

def cell(m):
    return "{:.2f} / {:.2f}; {:.2f} / {:.2f}; {:.3f}".format(m.get("adeM", 0), m.get("fdeM", 0), k6(m).get("minAdeM", 0),
                                                           k6(m).get("minFdeM", 0), k6(m).get("challengeMissRate", 0))

print("Cells: ADE / FDE (most likely mode); minADE_6 / minFDE_6; challenge miss rate MR_6; vehicles, metres.\n")
print("Every recording of the place, which the held-out model never saw, and the baselines on the same windows:\n")
print("| place | windows | constant velocity | map-based | held-out model |")
print("|---|---|---|---|---|")
for place in places:
    every = vehicles_at(f"{out}/{place}.all.json", place)
    ms = {m["method"]: m for m in every["methods"]} if every else {}
    cv = next((m for n, m in ms.items() if n.startswith("constant-velocity")), None)
    mb = next((m for n, m in ms.items() if n.startswith("map-based")), None)
    held = next((m for m in every["methods"] if m.get("kind") == "learned"), None) if every else None
    print(f"| {place} | {every['windows'] if every else 0} | " + " | ".join(cell(m) if m else "none" for m in (cv, mb, held)) + " |")

print("\nThe split's test recordings of the place: the model trained on every place and the held-out one, on the same windows:\n")
print("| place | windows | trained on every place | held-out model | minFDE_6 ratio |")
print("|---|---|---|---|---|")
for i, place in enumerate(places):
    split = vehicles_at(f"{out}/split.json", place)
    if split is None or split.get("place") != place:
        print(f"| {place} | 0 | no test recordings in the split | | |")
        continue
    # The learned methods in the order of --model: the whole split's model, then each place's held-out one.
    learned = [m for m in split["methods"] if m.get("kind") == "learned"]
    if len(learned) != 1 + len(places):
        print(f"| {place} | {split['windows']} | {len(learned)} learned methods scored, not {1 + len(places)} | | |")
        continue
    whole, held = learned[0], learned[1 + i]
    whole_fde, held_fde = k6(whole).get("minFdeM", 0), k6(held).get("minFdeM", 0)
    ratio = held_fde / whole_fde if whole_fde > 0 else float("nan")
    print(f"| {place} | {split['windows']} | {cell(whole)} | {cell(held)} | {ratio:.2f} |")
EOF
