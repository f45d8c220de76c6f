#!/usr/bin/env bash
# Revolutions to a steady state: runs on 2 threads from their ramp until the steady-state check of
# sim/engine/measurement.cpp holds (three successive average windows agree within
# simulation.steady_tolerance), each capped at 6 revolutions:
#   reference       the embedded scenario, as make demo runs it (the flanks' stick creeps, bounded to
#                   20 um across the running direction: docs/element_model.md, "Bounded creep");
#   elastic_stick   the same with the elastic stick the reference had until 2026-12-25
#                   (contact.block_pulley.stick_relaxation_time 0), which keeps each block's entry;
#   creeping_stick  the creep without its bound (contact.block_pulley.stick_creep_length 0);
#   all_features    assets/scenarios/p811_all_features.yaml, every feature of the physics work on
#                   with deformable sheaves (about 15 min of wall time on its own);
#   *_warm          reference_warm, elastic_stick_warm: the same from the warm start
#                   (simulation.warm_start: reduced, no ramp; docs/element_model.md "Warm start").
# Written to build/bench-results/steady.json, one entry per run: when the check first held, in
# seconds and in belt revolutions, the drift of the last windows when the run stopped, and the wall
# time. STEADY_RUNS="reference creeping_stick" picks runs.
set -euo pipefail
build=${1:-build}
out_dir="$build/bench-results"
mkdir -p "$out_dir"
bin="$build/pushbelt"
root="$(cd "$(dirname "$0")/.." && pwd)"
runs=${STEADY_RUNS:-"reference reference_warm elastic_stick creeping_stick all_features"}
elastic=(--set contact.block_pulley.stick_relaxation_time=0 --set contact.block_pulley.stick_creep_length=0)
warm=(--set simulation.warm_start=reduced --set simulation.ramp_time=0)
# One revolution of the belt at the scenario's operating point: L / (omega_p Rp).
rev=$("$bin" geometry --json | /usr/bin/python3 -c "import json,sys; g=json.load(sys.stdin); print(0.650/(100*g['Rp']))")
cap=$(/usr/bin/python3 -c "print(6*$rev)")
for name in $runs; do
  case "$name" in
    reference) args=() ;;
    reference_warm) args=("${warm[@]}") ;;
    elastic_stick) args=("${elastic[@]}") ;;
    elastic_stick_warm) args=("${elastic[@]}" "${warm[@]}") ;;
    creeping_stick) args=(--set contact.block_pulley.stick_creep_length=0) ;;
    all_features) args=("$root/assets/scenarios/p811_all_features.yaml") ;;
    *) echo "bench_steady.sh: unknown run '$name' in STEADY_RUNS (reference, reference_warm, elastic_stick, elastic_stick_warm, creeping_stick, all_features)" >&2; exit 2 ;;
  esac
  run="$out_dir/steady_$name"
  echo "steady state: $name"
  "$bin" run "${args[@]}" --out "$run" --force --threads 2 --quiet --set simulation.stop_at_steady_state=true \
    --set simulation.end_time="$cap" > "$run.log"
done
/usr/bin/python3 - "$out_dir" "$rev" $runs <<'PY'
import json, os, sys
out_dir, rev, names = sys.argv[1], float(sys.argv[2]), sys.argv[3:]
runs = []
for name in names:
    s = json.load(open(os.path.join(out_dir, "steady_" + name, "summary.json")))
    steady = s["status"] == "steady"
    runs.append({"name": name, "status": s["status"], "sim_seconds": s["sim_time"], "wall_seconds": s["wall_time"],
                 "steps": s["steps"], "steady_since_seconds": s["steady_since"] if steady else None,
                 "revolutions_to_steady": s["steady_since"] / rev if steady else None, "drift_at_stop": s["steady_drift"]})
    if steady:
        print("%s: steady after %.3f s = %.2f revolutions (drift %.4f at the stop); %.3f s simulated in %.1f s wall"
              % (name, s["steady_since"], s["steady_since"] / rev, s["steady_drift"], s["sim_time"], s["wall_time"]))
    else:
        print("%s: not steady within %.2f revolutions (%s; drift %.4f)" % (name, s["sim_time"] / rev, s["status"], s["steady_drift"]))
json.dump({"revolution_sim_seconds": rev, "runs": runs}, open(os.path.join(out_dir, "steady.json"), "w"), indent=1)
PY
echo "written: $out_dir/steady.json"
