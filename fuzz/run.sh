#!/usr/bin/env bash
# Runs one fuzz target, bounded, at low priority; prints its figures (docs/fuzzing.md).
# usage: [FUZZ_NICE=N] fuzz/run.sh TARGET SECONDS [extra libFuzzer flags, e.g. -runs=10000000]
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
# Inputs up to about 2.5 times the largest seed of their kind (6.3 KiB of YAML; the
# 22 KiB paper bag; a 1,000-obstacle message is 56 KiB of CDR).
case "$target" in
  bag_metadata|model_file|workspace_yaml|constants_yaml|params_file|ros_args|encode_line) max_len=16384 ;;
  cdr_scan) max_len=32768 ;;  # 4,000 beams with intensities
  *) max_len=65536 ;;
esac
# One fuzzer at a time on a shared machine: the lowest priority by default; FUZZ_NICE=10
# for the niceness the shared machine's other heavy jobs run at (docs/fuzzing.md).
nice -n "${FUZZ_NICE:-19}" cargo +nightly fuzz run -O -a -s none "$target" "corpus/$target" "seeds/$target" -- \
  -max_total_time="$seconds" -rss_limit_mb=256 -malloc_limit_mb=256 -timeout=1 \
  -max_len="$max_len" -print_final_stats=1 "$@" > "$log" 2>&1 || status=$?
status=${status:-0}
execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
rss=$(grep -o 'stat::peak_rss_mb: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
last=$(grep -E '^#[0-9]+' "$log" | tail -1 | grep -oE 'cov: [0-9]+ ft: [0-9]+ corp: [0-9]+/[0-9]+[a-zA-Z]*' || echo '?')
took=$(grep -oE 'Done [0-9]+ runs in [0-9]+ second' "$log" | grep -oE '[0-9]+ second' || echo "${seconds} second")
echo "$target: exit $status, ${took}s, execs $execs ($rate/s), $last, peak RSS ${rss} MB"
