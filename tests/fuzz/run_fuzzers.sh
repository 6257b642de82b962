#!/usr/bin/env bash
# Runs every libFuzzer target of tests/fuzz for a bounded time (the CI step of tools/setup.sh
# --sanitize). Each target starts from its committed seed corpus and its regression inputs and
# writes what it finds into a scratch corpus under WORK_DIR (never into the source tree). A crash,
# a violated property, a leak or a timeout stops that target with its input saved as
# WORK_DIR/<target>/crash-* (or leak-*, timeout-*): fix the defect, then commit the input to
# tests/fuzz/regressions/<target>/ so that every build replays it from then on.
# The targets run side by side (each libFuzzer process is one thread), so the wall time is one
# target's SECONDS_PER_TARGET, not the sum; on 2 cores three targets share the cores.
# Usage: run_fuzzers.sh FUZZ_BINARY_DIR FUZZ_SOURCE_DIR SECONDS_PER_TARGET WORK_DIR TARGET...
set -uo pipefail
bin=$1 src=$2 seconds=$3 work=$4
shift 4
declare -A pids
for target in "$@"; do
  mkdir -p "$work/$target/corpus"
  "$bin/fuzz_$target" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$work/$target/" \
    "$work/$target/corpus" "$src/corpus/$target" "$src/regressions/$target" >"$work/$target/fuzz.log" 2>&1 &
  pids[$target]=$!
done
failed=()
for target in "$@"; do
  wait "${pids[$target]}"
  status=$?
  log="$work/$target/fuzz.log"
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 || true)
  if [ "$status" -eq 0 ]; then
    echo "fuzz_$target: ${seconds} s, ${runs:-?} inputs, ${cov:-cov: ?} edges, no crash"
  else
    echo "fuzz_$target: FAILED (exit $status) after ${runs:-?} inputs; the input is in $work/$target/" >&2
    grep -E "ERROR|property violated|SUMMARY|Test unit written" "$log" | head -20 >&2
    failed+=("$target")
  fi
done
[ ${#failed[@]} -eq 0 ] || { echo "run_fuzzers: ${failed[*]} failed" >&2; exit 1; }
