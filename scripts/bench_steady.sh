#!/usr/bin/env bash
# Revolutions to a steady state: the reference run (the embedded scenario, as make demo runs it) on
# 2 threads from its ramp until the steady-state check of sim/engine/measurement.cpp holds (three
# successive average windows agree within simulation.steady_tolerance), capped at 6 revolutions.
# Written to build/bench-results/steady.json: when the check first held, in seconds and in belt
# revolutions, the drift of the last windows when the run stopped, and the wall time.
set -euo pipefail
build=${1:-build}
out_dir="$build/bench-results"
mkdir -p "$out_dir"
bin="$build/pushbelt"
# One revolution of the belt at the scenario's operating point: L / (omega_p Rp).
rev=$("$bin" geometry --json | /usr/bin/python3 -c "import json,sys; g=json.load(sys.stdin); print(0.650/(100*g['Rp']))")
cap=$(/usr/bin/python3 -c "print(6*$rev)")
run="$out_dir/steady_run"
"$bin" run --out "$run" --force --threads 2 --quiet --set simulation.stop_at_steady_state=true --set simulation.end_time="$cap" > "$run.log"
/usr/bin/python3 - "$run/summary.json" "$rev" "$out_dir/steady.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
rev = float(sys.argv[2])
steady = s["status"] == "steady"
out = {"revolution_sim_seconds": rev, "status": s["status"], "sim_seconds": s["sim_time"], "wall_seconds": s["wall_time"],
       "steps": s["steps"], "steady_since_seconds": s["steady_since"] if steady else None,
       "revolutions_to_steady": s["steady_since"] / rev if steady else None, "drift_at_stop": s["steady_drift"]}
json.dump(out, open(sys.argv[3], "w"), indent=1)
if steady:
    print("steady after %.3f s = %.2f revolutions (drift %.4f at the stop); %.3f s simulated in %.1f s wall"
          % (s["steady_since"], s["steady_since"] / rev, s["steady_drift"], s["sim_time"], s["wall_time"]))
else:
    print("not steady within %.2f revolutions (%s; drift %.4f)" % (s["sim_time"] / rev, s["status"], s["steady_drift"]))
PY
echo "written: $out_dir/steady.json"
