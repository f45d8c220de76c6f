#!/usr/bin/env bash
# make demo: the embedded reference scenario (P811 beltbox at MED) from geometry to an
# element-level run at steady state, written to the output folder.
set -euo pipefail
build=${1:-build}
out=${2:-out/demo}
mkdir -p "$out"
bin="$build/pushbelt"

echo "== pushbelt demo: the P811 reference variator (embedded scenario)"
"$bin" scenario > "$out/scenario.yaml"
"$bin" geometry
"$bin" geometry --json > "$out/geometry.json"
"$bin" geometry --sweep 9 > "$out/geometry_sweep.txt"
echo
echo "== element-level run: every block and ring layer, MED, Tp = 80 N m, Fs = 20 kN, until steady"
"$bin" run --out "$out/run" --set simulation.stop_at_steady_state=true --set simulation.end_time=0.4
echo
echo "Written: $out/scenario.yaml (resolved scenario), $out/geometry.json, $out/geometry_sweep.txt,"
echo "         $out/run/ (summary.json, timeseries.csv, blocks.csv, rings.csv, wrap.csv)"
"$bin" render --out "$out/reference_belt.png" --camera isometric --width 1920 --height 1080
echo "Rendered: $out/reference_belt.png"
