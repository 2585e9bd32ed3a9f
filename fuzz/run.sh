#!/usr/bin/env bash
# Runs one fuzz target, bounded, at low priority; prints its figures (docs/fuzzing.md).
# usage: fuzz/run.sh TARGET SECONDS [extra libFuzzer flags]
# The corpus grows in fuzz/corpus/TARGET (from fuzz/seeds/TARGET); crashes go to
# fuzz/artifacts/TARGET; the whole libFuzzer output to fuzz/logs/TARGET.log.
set -euo pipefail
cd "$(dirname "$0")"
target=$1
seconds=$2
shift 2
mkdir -p "corpus/$target" "seeds/$target" logs
log="logs/$target.log"
# The bag targets write each input to a file: keep those in memory.
export TMPDIR=/dev/shm
nice -n 15 cargo +nightly fuzz run -O -a -s none "$target" "corpus/$target" "seeds/$target" -- \
  -max_total_time="$seconds" -rss_limit_mb=256 -malloc_limit_mb=256 -timeout=1 \
  -max_len=65536 -print_final_stats=1 "$@" > "$log" 2>&1 || status=$?
status=${status:-0}
execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
rss=$(grep -o 'stat::peak_rss_mb: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
last=$(grep -E '^#[0-9]+' "$log" | tail -1 | grep -oE 'cov: [0-9]+ ft: [0-9]+ corp: [0-9]+/[0-9]+[a-zA-Z]*' || echo '?')
echo "$target: exit $status, ${seconds}s, execs $execs ($rate/s), $last, peak RSS ${rss} MB"
