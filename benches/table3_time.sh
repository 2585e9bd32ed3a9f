#!/usr/bin/env bash
# Whole-process timing of Table 3 (issue 12), the lead's check of the learning rate:
#
#   cargo build --release && nice -n 0 benches/table3_time.sh [BINARY] [THREADS]
#
# Runs `experiment table3 --runs 20 --seed 1` (20 runs x 25 versions, 50,287,812 learning
# steps with the paper's constants) on THREADS threads (default 2), then prints the wall and
# CPU time (bash's `time`), the steps (summed from table3.json) per CPU-second and per wall
# second, and the SHA-256 of the output files: compare them between builds for bit-identity.
# Run it on an otherwise idle machine; with other work running the CPU figure still holds
# roughly, the wall figure does not.
set -euo pipefail
bin=${1:-target/release/reflex-nav}
threads=${2:-2}
out=$(mktemp -d)
TIMEFORMAT='%R %U %S'
t=$( { time "$bin" experiment table3 --runs 20 --seed 1 --threads "$threads" --out "$out" >/dev/null; } 2>&1 )
read -r wall user sys <<<"$t"
steps=$(awk '/"steps": \[/ {on = 1; next} on && /\]/ {on = 0} on {gsub(/[ ,]/, ""); s += $0} END {print s}' "$out/table3.json")
awk -v w="$wall" -v u="$user" -v s="$sys" -v n="$steps" -v t="$threads" 'BEGIN {
  printf "table3 --runs 20 on %d threads: %d learning steps, %.2f s wall, %.2f s CPU (user %.2f, sys %.2f)\n", t, n, w, u + s, u, s
  printf "  %.2f M steps per CPU-second (per core), %.2f M steps per wall second\n", n / (u + s) / 1e6, n / w / 1e6
}'
(cd "$out" && sha256sum table3.csv table3.json table3.md table3.svg)
echo "  output files in $out"
