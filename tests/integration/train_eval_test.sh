#!/usr/bin/env bash
# roadcast-train and roadcast-eval as a user runs them: a short synthetic training with
# checkpoints, a resumed continuation, stream 2 and a stream 1 regularized by it, an evaluation
# writing Markdown, JSON and SVG with the models beside the baselines, and a corrupt model refused
# with a message.
set -u
train=$1 eval=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
cat > "$dir/train.pbtxt" <<'CFG'
data { synthetic { agents: 30 duration_s: 12 warmup_s: 10 } synthetic_train_scenes: 2 observed_steps: 10 predicted_steps: 10 }
schedule { steps: 40 warm_up_steps: 10 batch_size: 16 checkpoint_every_steps: 20 validate_every_steps: 20 }
stream1 { hidden_size: 8 }
CFG
"$train" --config "$dir/train.pbtxt" --out "$dir/m.rcmodel" --model-id tiny 2>"$dir/train.log" || { echo "train failed"; cat "$dir/train.log"; fail=1; }
grep -q "training stream 1 100%" "$dir/train.log" || { echo "no progress shown"; fail=1; }
[ -s "$dir/m.rcmodel.checkpoint" ] || { echo "no checkpoint"; fail=1; }
"$train" --config "$dir/train.pbtxt" --out "$dir/m.rcmodel" --model-id tiny --steps 60 --resume 2>"$dir/resume.log" || { echo "resume failed"; cat "$dir/resume.log"; fail=1; }
grep -q "resumed from .* at step 40" "$dir/resume.log" || { echo "did not resume at step 40"; cat "$dir/resume.log"; fail=1; }
grep -q "60 steps" "$dir/resume.log" || { echo "did not continue to 60 steps"; fail=1; }

# Stream 2, then stream 1 regularized by its clusters.
"$train" --config "$dir/train.pbtxt" --stream 2 --out "$dir/s2.rcmodel" 2>"$dir/s2.log" || { echo "stream 2 failed"; cat "$dir/s2.log"; fail=1; }
grep -q "persistence's validation MSE" "$dir/s2.log" || { echo "stream 2 without its baseline"; fail=1; }
sed "s|stream1 { hidden_size: 8 }|stream1 { hidden_size: 8 regularization { enabled: true stream2: LEARNED stream2_model: \"$dir/s2.rcmodel\" } }|" \
  "$dir/train.pbtxt" > "$dir/reg.pbtxt"
"$train" --config "$dir/reg.pbtxt" --out "$dir/reg.rcmodel" --model-id tiny-reg 2>"$dir/reg.log" || { echo "regularized training failed"; cat "$dir/reg.log"; fail=1; }
grep -q "spectral-cluster regularization .*s2.rcmodel" "$dir/reg.log" || { echo "no regularization"; cat "$dir/reg.log"; fail=1; }

cat > "$dir/eval.pbtxt" <<'CFG'
data { synthetic { agents: 30 duration_s: 12 warmup_s: 10 } synthetic_train_scenes: 2 observed_steps: 10 predicted_steps: 10 }
CFG
"$eval" --config "$dir/eval.pbtxt" --model "$dir/m.rcmodel" --model "$dir/reg.rcmodel" --markdown "$dir/r.md" --json "$dir/r.json" --plots "$dir/plots" \
  >"$dir/out.md" 2>"$dir/eval.log" || { echo "eval failed"; cat "$dir/eval.log"; fail=1; }
grep -q "^| constant-velocity-k1 | baseline |" "$dir/out.md" || { echo "no baseline row"; cat "$dir/out.md"; fail=1; }
grep -q "^| tiny | learned |" "$dir/out.md" || { echo "no model row"; cat "$dir/out.md"; fail=1; }
grep -q "^| tiny-reg | learned |" "$dir/out.md" || { echo "no regularized model row"; fail=1; }
cmp -s "$dir/out.md" "$dir/r.md" || { echo "--markdown differs from stdout"; fail=1; }
grep -q '"method": "tiny"' "$dir/r.json" || { echo "model missing from JSON"; fail=1; }
grep -q "<polyline" "$dir/plots/rmse.svg" || { echo "no RMSE lines"; fail=1; }
grep -q "<polyline" "$dir/plots/theta.svg" || { echo "no theta' lines"; fail=1; }
grep -q "<ellipse" "$dir/plots/forecasts.svg" || { echo "no forecast ellipses"; fail=1; }

head -c 1000 "$dir/m.rcmodel" > "$dir/cut.rcmodel"
if "$eval" --config "$dir/eval.pbtxt" --model "$dir/cut.rcmodel" >/dev/null 2>"$dir/cut.log"; then
  echo "a truncated model was accepted"; fail=1
fi
grep -q "cut.rcmodel" "$dir/cut.log" || { echo "the refusal does not name the file"; cat "$dir/cut.log"; fail=1; }
exit $fail
