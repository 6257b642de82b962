#!/usr/bin/env bash
# Leaks: the closed-loop LQR scenario through the master (`flexarm run lqr_30deg.ssd`, shortened to
# --stop 0.2, i.e. 2000 base steps of plant and rig and 200 controller samples, a row at every base
# step (--output-interval 1e-4, the scenario itself writes one per 1 ms), every FMU loaded
# with dlopen and unloaded again) under valgrind memcheck (memcheck_run.sh). Passes when memcheck
# reports zero errors and zero definitely lost bytes, the run itself succeeded, and the CSV holds
# every row.
# Usage: valgrind_closed_loop.sh FLEXARM SCENARIO_DIR WORK_DIR
set -euo pipefail
flexarm=$1 scenarios=$2 work=$3
csv="$work/lqr_valgrind.csv"
rm -f "$csv"
"$(dirname "${BASH_SOURCE[0]}")/memcheck_run.sh" "$work" "$flexarm" run "$scenarios/lqr_30deg.ssd" --stop 0.2 \
  --output-interval 1e-4 -o "$csv" | grep -v '^PASS'
rows=$(($(wc -l <"$csv") - 1))
[ "$rows" -eq 2001 ] || { echo "FAIL: $csv holds $rows rows, expected 2001" >&2; exit 1; }
echo "PASS: 0 memcheck errors, 0 bytes definitely lost, $rows rows"
