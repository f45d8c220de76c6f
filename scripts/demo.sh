#!/usr/bin/env bash
# make demo: runs the embedded reference scenario and writes its numbers (and, as the simulator
# grows, its pictures) to the output folder, then says where they are.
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
echo "Written: $out/scenario.yaml (resolved scenario), $out/geometry.json, $out/geometry_sweep.txt"
