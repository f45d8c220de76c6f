#!/usr/bin/env bash
# The lean baseline kernel of the performance issue (BASELINE_KERNEL, default
# ../shared/bench/kernel_bench.cpp: 360 blocks, 24 x 120 ring nodes, every contact active),
# compiled as the issue says (g++ -O3 -march=native -fopenmp) into BUILD/bench-results.
#
#   bench_baseline.sh BUILD --binary     prints the compiled kernel's path (nothing if no source)
#   bench_baseline.sh BUILD LABEL        runs it 3 times on 1 and on 2 threads and writes
#                                        BUILD/bench-results/baseline_LABEL.json (us per step)
#
# `make bench` runs it before and after the step benchmarks, so the ratio of our step to the
# kernel's is taken in the same minutes and survives a machine whose speed drifts.
set -euo pipefail
build=${1:?usage: bench_baseline.sh BUILD --binary|LABEL}
what=${2:?usage: bench_baseline.sh BUILD --binary|LABEL}
out_dir="$build/bench-results"
mkdir -p "$out_dir"
src=${BASELINE_KERNEL:-"$(dirname "$0")/../../shared/bench/kernel_bench.cpp"}
bin="$out_dir/kernel_bench"
if [ ! -f "$src" ]; then
  echo "bench_baseline: no baseline kernel at $src (set BASELINE_KERNEL): ratios left out" >&2
  exit 0
fi
[ "$bin" -nt "$src" ] || g++ -O3 -march=native -fopenmp -o "$bin" "$src"
if [ "$what" = --binary ]; then
  echo "$bin"
  exit 0
fi
entries=()
for threads in 1 2; do
  runs=()
  for _ in 1 2 3; do
    runs+=("$(OMP_NUM_THREADS=$threads "$bin" 360 120 | sed -n 's/.*: \([0-9.]*\) us\/step.*/\1/p')")
  done
  echo "baseline kernel ($what), $threads thread(s): ${runs[*]} us/step"
  entries+=("\"threads_$threads\": [$(IFS=,; echo "${runs[*]}")]")
done
( IFS=,; echo "{${entries[*]}}" ) > "$out_dir/baseline_$what.json"
