#!/usr/bin/env bash
# Whole-run timing: the reference belt (MED, 100 rad/s) for one belt revolution, with 1 and 2
# threads, written to build/bench-results/revolution.json (wall seconds per revolution).
set -euo pipefail
build=${1:-build}
out_dir="$build/bench-results"
mkdir -p "$out_dir"
bin="$build/pushbelt"
# One revolution of the belt: L / (omega_p Rp) with Rp at MED.
rev=$("$bin" geometry --json | /usr/bin/python3 -c "import json,sys; g=json.load(sys.stdin); print(0.650/(100*g['Rp']))")
results=()
for threads in 1 2; do
  run="$out_dir/revolution_t$threads"
  "$bin" run --out "$run" --threads "$threads" --quiet --set simulation.end_time="$rev" > "$run.log"
  wall=$(/usr/bin/python3 -c "import json; print(json.load(open('$run/summary.json'))['wall_time'])")
  steps=$(/usr/bin/python3 -c "import json; print(json.load(open('$run/summary.json'))['steps'])")
  echo "one revolution ($rev s simulated, $steps steps) on $threads thread(s): $wall s wall"
  results+=("\"threads_$threads\": {\"wall_seconds\": $wall, \"steps\": $steps, \"us_per_step\": $(/usr/bin/python3 -c "print($wall/$steps*1e6)")}")
done
( IFS=,; echo "{\"revolution_sim_seconds\": $rev, ${results[*]}}" ) > "$out_dir/revolution.json"
echo "written: $out_dir/revolution.json"
