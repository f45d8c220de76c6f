#!/usr/bin/env bash
# Whole-run timing: the reference belt (MED, 100 rad/s) for one belt revolution, with 1 and 2
# threads, written to build/bench-results/revolution.json (wall seconds per revolution); the same
# for every physics feature on (assets/scenarios/p811_all_features.yaml, deformable sheaves: the
# configuration the performance issue's criteria are taken on), as all_features_threads_N.
#
# Beside each run, in the same minute, the lean baseline kernel of the performance issue
# (scripts/bench_baseline.sh) on as many threads: the ratio of our step to it survives a machine
# whose speed drifts between runs. Without the baseline's source the ratio is left out, with a note.
set -euo pipefail
build=${1:-build}
out_dir="$build/bench-results"
mkdir -p "$out_dir"
bin="$build/pushbelt"
baseline_bin=$("$(dirname "$0")/bench_baseline.sh" "$build" --binary)
have_baseline=0
[ -n "$baseline_bin" ] && have_baseline=1
# One revolution of the belt: L / (omega_p Rp) with Rp at MED.
rev=$("$bin" geometry --json | /usr/bin/python3 -c "import json,sys; g=json.load(sys.stdin); print(0.650/(100*g['Rp']))")
results=()
kernel_us() { OMP_NUM_THREADS=$1 "$baseline_bin" 360 120 | sed -n 's/.*: \([0-9.]*\) us\/step.*/\1/p'; }
all_features="$(dirname "$0")/../assets/scenarios/p811_all_features.yaml"
for config in reference all_features; do
for threads in 1 2; do
  run="$out_dir/revolution_t$threads"
  key="threads_$threads"
  scenario=()
  if [ "$config" = all_features ]; then
    run="$out_dir/revolution_all_features_t$threads"
    key="all_features_threads_$threads"
    scenario=("$all_features")
  fi
  # The kernel just before and just after the run (its 2000 steps take a second, the run minutes;
  # this machine's speed moves by tens of per cent within minutes): the ratio takes their mean.
  [ "$have_baseline" = 1 ] && kernel_before=$(kernel_us "$threads")
  "$bin" run "${scenario[@]}" --out "$run" --force --threads "$threads" --quiet --set simulation.end_time="$rev" > "$run.log"
  wall=$(/usr/bin/python3 -c "import json; print(json.load(open('$run/summary.json'))['wall_time'])")
  steps=$(/usr/bin/python3 -c "import json; print(json.load(open('$run/summary.json'))['steps'])")
  ours=$(/usr/bin/python3 -c "print($wall/$steps*1e6)")
  entry="\"$key\": {\"wall_seconds\": $wall, \"steps\": $steps, \"us_per_step\": $ours"
  line="$config: one revolution ($rev s simulated, $steps steps) on $threads thread(s): $wall s wall, $ours us/step"
  if [ "$have_baseline" = 1 ]; then
    kernel_after=$(kernel_us "$threads")
    kernel=$(/usr/bin/python3 -c "print(0.5 * ($kernel_before + $kernel_after))")
    ratio=$(/usr/bin/python3 -c "print($ours/$kernel)")
    entry="$entry, \"baseline_kernel_us_per_step\": $kernel, \"baseline_kernel_before_after\": [$kernel_before, $kernel_after], \"ratio_to_baseline\": $ratio"
    line="$line; baseline kernel $kernel_before / $kernel_after us/step before / after, ratio $ratio to their mean"
  fi
  echo "$line"
  results+=("$entry}")
done
done
( IFS=,; echo "{\"revolution_sim_seconds\": $rev, ${results[*]}}" ) > "$out_dir/revolution.json"
echo "written: $out_dir/revolution.json"
