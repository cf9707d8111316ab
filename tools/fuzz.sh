#!/usr/bin/env bash
# Fuzzing: builds the libFuzzer targets (clang-14, ASan and UBSan) in build-fuzz, seeds each
# target's corpus (roadcast-fuzz-seeds: the shipped configs, models and profiles, synthetic
# samples, and the recordings in ../shared/data when present), then runs every target for
# --seconds, two at a time. The corpora grow in build-fuzz/corpus from run to run; a crashing
# input lands in build-fuzz/crashes/<target>/ (and fails the run): minimize it and keep it in
# fuzz/regressions/<target>/, where ctest replays it in every build.
#   tools/fuzz.sh [--seconds N] [--jobs N] [--seed N] [target...]
# (default: 60 s, 2 jobs, a random seed, every target; tools/test.sh runs 20 s with seed 1)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=60
jobs=2
seed=0
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) targets+=("$1"); shift ;;
  esac
done
all=(dataset_reader text_config model_file dds_profile mcap_recording map_file projector_info agent_frame traffic_graph trajectory_forecast spectrum_forecast tracked_objects)
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")

"$root/tools/setup-deps.sh"
build="${ROADCAST_FUZZ_BUILD_DIR:-$root/build-fuzz}"
# -O1 with assertions on (no NDEBUG): Eigen's index checks are worth their cost here.
cmake -S "$root" -B "$build" -DROADCAST_FUZZ=ON -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g" -DCMAKE_C_FLAGS_RELEASE="-O1 -g" >/dev/null
fuzzers=()
for t in "${targets[@]}"; do fuzzers+=(--target "fuzz_$t"); done
cmake --build "$build" -j"$(nproc)" --target roadcast-fuzz-seeds "${fuzzers[@]}"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:symbolize=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
seeds="$build/seeds"
"$build/fuzz/roadcast-fuzz-seeds" "$seeds" --source "$root" --data "$root/../shared/data"

mkdir -p "$build/logs"
run() {
  local t="$1" corpus="$build/corpus/$1" crashes="$build/crashes/$1" dirs=()
  mkdir -p "$corpus" "$crashes"
  dirs=("$corpus" "$seeds/$t")
  [ -d "$root/fuzz/regressions/$t" ] && dirs+=("$root/fuzz/regressions/$t")
  # Merged seeds first; every input may take 10 s (a cost bound), 2 GB of memory.
  "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -seed="$seed" -use_value_profile=1 -print_final_stats=1 -artifact_prefix="$crashes/" \
    "${dirs[@]}" >"$build/logs/$t.log" 2>&1
}
failed=()
pids=()
names=()
for t in "${targets[@]}"; do
  run "$t" & pids+=($!); names+=("$t")
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || failed+=("${names[0]}")
    pids=("${pids[@]:1}"); names=("${names[@]:1}")
  fi
done
for i in "${!pids[@]}"; do wait "${pids[$i]}" || failed+=("${names[$i]}"); done

# One line a target: from libFuzzer's final stats and the corpus it holds.
printf '| target | runs | execs/s | coverage (edges) | corpus | crashes |\n|---|---|---|---|---|---|\n' | tee "$build/REPORT.md"
for t in "${targets[@]}"; do
  log="$build/logs/$t.log"
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo 0)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo 0)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo 0)
  corpus=$(find "$build/corpus/$t" -type f | wc -l)
  crashes=$(find "$build/crashes/$t" -type f | wc -l)
  printf '| %s | %s | %s | %s | %s | %s |\n' "$t" "$runs" "$rate" "$cov" "$corpus" "$crashes" | tee -a "$build/REPORT.md"
done
if [ ${#failed[@]} -gt 0 ]; then
  for t in "${failed[@]}"; do
    echo "fuzz: $t failed; its log: $build/logs/$t.log" >&2
    grep -m1 -A12 "ERROR: \|fuzz property broken\|runtime error" "$build/logs/$t.log" >&2 || tail -20 "$build/logs/$t.log" >&2
  done
  exit 1
fi
