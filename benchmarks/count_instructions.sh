#!/bin/bash
# Instructions per point of PFF, the naive loop and the streaming read on
# every Table II row, counted by callgrind (valgrind). The warm-up frame is
# outside the count. Usage: benchmarks/count_instructions.sh [build dir]
set -euo pipefail
build=${1:-build/release}
tool="$build/benchmarks/pff_instructions"
[ -x "$tool" ] || { echo "count_instructions: build $tool first" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "count_instructions: valgrind is not installed" >&2; exit 2; }
frames=5
echo "| row | points | PFF [instr/point] | naive [instr/point] | stream read [instr/point] | naive / PFF |"
echo "|---|---|---|---|---|---|"
for row in Camera60_NoStairs Vlp360_NoStairs Vlp180_NoStairs Camera60_Stairs Vlp360_Stairs Vlp180_Stairs; do
  declare -A per_point=()
  points=0
  for what in pff naive stream; do
    # The first toggled call is the warm-up frame: count the second only.
    out=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null --collect-atstart=no \
          --toggle-collect='*measured*' "$tool" "$row" "$what" "$frames" 2>&1)
    warm=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null --collect-atstart=no \
          --toggle-collect='*measured*' "$tool" "$row" "$what" 0 2>&1)
    total=$(echo "$out" | sed -n 's/.*refs: *\([0-9,]*\).*/\1/p' | tr -d ,)
    base=$(echo "$warm" | sed -n 's/.*refs: *\([0-9,]*\).*/\1/p' | tr -d ,)
    points=$(echo "$out" | sed -n 's/^points \([0-9]*\).*/\1/p')
    per_point[$what]=$(awk -v t="$total" -v b="$base" -v n="$points" -v f="$frames" 'BEGIN { printf "%.1f", (t - b) / (n * f) }')
  done
  ratio=$(awk -v a="${per_point[naive]}" -v b="${per_point[pff]}" 'BEGIN { printf "%.2f", a / b }')
  echo "| $row | $points | ${per_point[pff]} | ${per_point[naive]} | ${per_point[stream]} | $ratio |"
done
