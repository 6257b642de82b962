#!/usr/bin/env bash
# The soak before a release (docs/robustness.md): the robustness tests at release scale, one stage
# after another, each ending with one summary line of its counts and its time; the last line says
# whether every stage passed. Run by `tools/setup.sh --soak`, which configures and builds both
# trees first; every count and duration is an option, so that a short run tests the script.
#   api-fuzz   the FMI API fuzzing of every project FMU (fmu_api_fuzz_test) under ASan and UBSan,
#              --api-calls calls per FMU (default 10^7), the FMUs --jobs at a time
#   libfuzzer  every libFuzzer target of the sanitizer build for --fuzz-seconds (default 3600),
#              side by side, from their seed corpora (tests/fuzz/run_fuzzers.sh)
#   memory     the instance-cycle memory test, --cycles per FMU (default 10^5; TwoLinkArm a tenth)
#   threads    the threads tests with --thread-systems systems at once (default 8), the LQR loop
#              for --thread-seconds simulated (default 10)
#   valgrind   memcheck over `flexarm run` of every shipped scenario, to --valgrind-stop seconds
#              (default: each scenario's own stop time)
# Usage: tools/soak.sh --build DIR --sanitize-build DIR [--api-calls N] [--fuzz-seconds S]
#          [--cycles N] [--thread-systems N] [--thread-seconds S] [--valgrind-stop S] [--jobs N]
#          [--stages LIST]   (comma-separated, default api-fuzz,libfuzzer,memory,threads,valgrind)
# The logs of every stage are kept in <sanitize build>/soak/.
set -uo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build= sanitize_build= api_calls=10000000 fuzz_seconds=3600 cycles=100000 thread_systems=8 thread_seconds=10
valgrind_stop= jobs=2 stages=api-fuzz,libfuzzer,memory,threads,valgrind
whole() { [[ "$2" =~ ^[0-9]+$ ]] && [ "$2" -ge "$3" ] || { echo "soak: $1 is a whole number >= $3, not '$2'" >&2; exit 2; }; }
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift ;;
    --sanitize-build) sanitize_build=$2; shift ;;
    --api-calls) whole "$1" "$2" 3000; api_calls=$2; shift ;;
    --fuzz-seconds) whole "$1" "$2" 1; fuzz_seconds=$2; shift ;;
    --cycles) whole "$1" "$2" 100; cycles=$2; shift ;;
    --thread-systems) whole "$1" "$2" 2; thread_systems=$2; shift ;;
    --thread-seconds) whole "$1" "$2" 1; thread_seconds=$2; shift ;;
    --valgrind-stop) [[ "$2" =~ ^[0-9]*\.?[0-9]+$ ]] || { echo "soak: --valgrind-stop is a time in seconds, not '$2'" >&2; exit 2; }
                     valgrind_stop=$2; shift ;;
    --jobs) whole "$1" "$2" 1; jobs=$2; shift ;;
    --stages) stages=$2; shift ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    *) echo "soak: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
[ -d "$build" ] && [ -d "$sanitize_build" ] || { echo "soak: --build and --sanitize-build name the two build folders" >&2; exit 2; }
build=$(cd "$build" && pwd) sanitize_build=$(cd "$sanitize_build" && pwd)
logs=$sanitize_build/soak
mkdir -p "$logs"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

failed=()
summary() { printf '%-10s %s\n' "$1:" "${*:2}"; }
elapsed() { local s=$(($(date +%s) - $1)); printf '%dh%02dm%02ds' $((s / 3600)) $((s % 3600 / 60)) $((s % 60)); }

stage_api_fuzz() {
  local program=$sanitize_build/tests/robustness/fmu_api_fuzz_test started=$(date +%s) fmus fmu bad=0
  # The test's parameters, one per FMU: "  RandomCallSequences.../FlexibleArm  # GetParam() = ...".
  fmus=$("$program" --gtest_list_tests | awk '/^  / {print $1}' | sed 's|.*/||')
  for fmu in $fmus; do echo "$fmu"; done |
    FLEXARM_API_FUZZ_CALLS=$api_calls xargs -P "$jobs" -I{} sh -c \
      '"$0" --gtest_filter="*/{}" >"$1/api_fuzz_{}.log" 2>&1 || echo "{}" >>"$1/api_fuzz_failed"' "$program" "$logs"
  local calls total=0 count=0 worst=""
  for fmu in $fmus; do
    calls=$(sed -n "s/^$fmu: \([0-9]*\) calls in all$/\1/p" "$logs/api_fuzz_$fmu.log")
    total=$((total + ${calls:-0})); count=$((count + 1))
  done
  if [ -s "$logs/api_fuzz_failed" ]; then bad=$(wc -l <"$logs/api_fuzz_failed"); worst=", FAILED: $(tr '\n' ' ' <"$logs/api_fuzz_failed")"; fi
  summary api-fuzz "$count FMUs x $api_calls calls under ASan+UBSan: $total calls, $bad failed$worst ($(elapsed "$started"))"
  rm -f "$logs/api_fuzz_failed"
  [ "$bad" -eq 0 ] && [ "$count" -gt 0 ]
}

stage_libfuzzer() {
  local started=$(date +%s) targets=() line status
  for program in "$sanitize_build"/tests/fuzz/fuzz_*; do [ -x "$program" ] && targets+=("${program##*/fuzz_}"); done
  [ ${#targets[@]} -gt 0 ] || { summary libfuzzer "no fuzz targets in $sanitize_build/tests/fuzz"; return 1; }
  "$root/tests/fuzz/run_fuzzers.sh" "$sanitize_build/tests/fuzz" "$root/tests/fuzz" "$fuzz_seconds" "$logs/fuzz" \
    "${targets[@]}" >"$logs/libfuzzer.log" 2>&1
  status=$?
  while read -r line; do summary libfuzzer "$line"; done < <(grep -E '^fuzz_' "$logs/libfuzzer.log")
  summary libfuzzer "${#targets[@]} targets x ${fuzz_seconds} s side by side, $([ "$status" -eq 0 ] && echo "no crash" || echo FAILED) ($(elapsed "$started"))"
  return "$status"
}

stage_memory() {
  local program=$build/tests/robustness/instance_cycles_memory_test started=$(date +%s) status
  FLEXARM_MEMORY_CYCLES=$cycles "$program" >"$logs/memory.log" 2>&1
  status=$?
  local heap resident lines
  lines=$(grep -c ' cycles after ' "$logs/memory.log")
  heap=$(sed -n 's/.*heap in use \([-+0-9]*\) bytes.*/\1/p' "$logs/memory.log" | sort -n | tail -1)
  resident=$(sed -n 's/.*VmRSS [0-9]* -> [0-9]* kB (\([-+0-9]*\) kB.*/\1/p' "$logs/memory.log" | sort -n | tail -1)
  summary memory "$lines FMUs x $cycles cycles (TwoLinkArm $((cycles / 10))): largest heap growth ${heap:-?} bytes," \
                 "largest VmRSS growth ${resident:-?} kB, $([ "$status" -eq 0 ] && echo passed || echo FAILED) ($(elapsed "$started"))"
  return "$status"
}

stage_threads() {
  local program=$build/tests/robustness/concurrent_systems_test started=$(date +%s) status
  FLEXARM_THREAD_SYSTEMS=$thread_systems FLEXARM_THREAD_SECONDS=$thread_seconds "$program" >"$logs/threads.log" 2>&1
  status=$?
  local passed
  passed=$(sed -n 's/^\[  PASSED  \] \([0-9]*\) tests\{0,1\}\..*/\1/p' "$logs/threads.log")
  summary threads "$thread_systems systems at once, the LQR loop for $thread_seconds s, the two-link loop for 0.2 s:" \
                  "${passed:-0} of 3 tests passed, $([ "$status" -eq 0 ] && echo "bit-identical to one after another" || echo FAILED) ($(elapsed "$started"))"
  return "$status"
}

stage_valgrind() {
  local started=$(date +%s) scenarios=0 bad=() name args
  for ssd in "$build"/scenarios/*.ssd; do
    name=$(basename "$ssd" .ssd)
    args=(run "$ssd" -o "$logs/valgrind/$name/$name.csv")
    [ -n "$valgrind_stop" ] && args+=(--stop "$valgrind_stop")
    if "$root/tests/robustness/memcheck_run.sh" "$logs/valgrind/$name" "$build/tools/flexarm" "${args[@]}" \
         >"$logs/valgrind_$name.log" 2>&1; then
      scenarios=$((scenarios + 1))
    else
      bad+=("$name")
    fi
  done
  summary valgrind "$scenarios of $((scenarios + ${#bad[@]})) scenarios to ${valgrind_stop:-their stop time}${valgrind_stop:+ s}:" \
                   "0 memcheck errors and 0 bytes definitely lost${bad[*]:+; FAILED: ${bad[*]}} ($(elapsed "$started"))"
  [ ${#bad[@]} -eq 0 ]
}

soak_started=$(date +%s)
IFS=, read -r -a chosen <<<"$stages"
for stage in "${chosen[@]}"; do
  case "$stage" in
    api-fuzz|libfuzzer|memory|threads|valgrind) "stage_${stage//-/_}" || failed+=("$stage") ;;
    *) echo "soak: unknown stage '$stage' (api-fuzz, libfuzzer, memory, threads, valgrind)" >&2; exit 2 ;;
  esac
done
if [ ${#failed[@]} -eq 0 ]; then
  summary soak "every stage passed ($(elapsed "$soak_started")); logs in $logs"
else
  summary soak "FAILED: ${failed[*]} ($(elapsed "$soak_started")); logs in $logs"
  exit 1
fi
