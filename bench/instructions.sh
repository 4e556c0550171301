#!/usr/bin/env bash
# Instructions per node per force evaluation of the whole lumped-mass step (OC3 surge, RK2, 5 substeps per 0.01 s),
# from two callgrind runs whose difference removes the set-up. Usage: bench/instructions.sh BUILD_DIR [SEGMENTS]
set -euo pipefail
build="${1:-build/release}"
segments="${2:-20}"
exe="$build/bench/lm_instructions"
tmp="$(mktemp -d)"
ir() { valgrind --tool=callgrind --callgrind-out-file="$tmp/$1.out" "$exe" "$2" "$segments" >/dev/null 2>&1
       grep -E '^(summary|totals):' "$tmp/$1.out" | head -1 | awk '{print $2}'; }
a=$(ir a 50)
b=$(ir b 150)
nodes=$((3 * (segments + 1)))
python3 - "$a" "$b" "$nodes" <<'PY'
import sys
a, b, nodes = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
evaluations = 100 * 5 * 2  # 100 coupling steps x 5 substeps x 2 RK2 evaluations
print(f"instructions per node per force evaluation (whole step): {(b - a) / (evaluations * nodes):.1f}")
PY
rm -rf "$tmp"
