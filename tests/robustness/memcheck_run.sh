#!/usr/bin/env bash
# `flexarm run ARGS...` under valgrind memcheck: full leak check, definite leaks counted as errors.
# Prints memcheck's summary lines, then "PASS: ..." or "FAIL: ..." with the log's first findings;
# exits 0 when memcheck reports 0 errors and 0 bytes definitely lost and the run itself succeeded.
# The log and the run's stdout are kept in WORK_DIR (memcheck.log, stdout.txt).
# Usage: memcheck_run.sh WORK_DIR FLEXARM ARGS...
set -euo pipefail
work=$1 flexarm=$2
shift 2
mkdir -p "$work"
log="$work/memcheck.log"
rm -f "$log"
status=0
valgrind --tool=memcheck --leak-check=full --show-leak-kinds=definite --errors-for-leak-kinds=definite \
  --error-exitcode=99 --track-origins=no --num-callers=30 --log-file="$log" \
  "$flexarm" "$@" >"$work/stdout.txt" 2>&1 || status=$?
grep -E "ERROR SUMMARY|definitely lost|indirectly lost|possibly lost|in use at exit|total heap usage" "$log" | sed 's/^==[0-9]*== */memcheck: /'
if [ "$status" -ne 0 ]; then
  echo "FAIL: valgrind/flexarm exit status $status (99: memcheck errors or definite leaks)" >&2
  cat "$work/stdout.txt" >&2
  grep -B2 -A25 -E "definitely lost in|Invalid|uninitialised|Mismatched" "$log" | head -150 >&2 || true
  exit 1
fi
grep -q "ERROR SUMMARY: 0 errors" "$log" || { echo "FAIL: memcheck reported errors" >&2; exit 1; }
if grep -q "definitely lost:" "$log"; then
  grep -q "definitely lost: 0 bytes" "$log" || { echo "FAIL: definitely lost bytes" >&2; exit 1; }
fi
echo "PASS: 0 memcheck errors, 0 bytes definitely lost"
