#!/usr/bin/env bash
# The install tree: `cmake --install BUILD --prefix P` into a temporary prefix, then every command
# from there, in a folder outside the build, under strace, which must show no file of the source
# or build tree opened, stat'ed or executed (the installed program finds its files from its own
# prefix, tools/importer/program_path.hpp). Asserted:
#   - P/share/flexarm/fmus/ holds the same files, byte for byte, as the build's FMU folder, and the
#     scenarios, cross-check sets and plotting script are there; P/bin has flexarm and flexarm-model;
#   - `flexarm --version` is "flexarm VERSION (commit C)" with C what git says of the source tree
#     (", with uncommitted changes" when tracked files differ; "built outside git" without git),
#     and every installed FMU's generationTool is the same text;
#   - `flexarm run P/share/flexarm/scenarios/lqr_30deg.ssp` writes the same CSV, byte for byte, as
#     the build tree's program running the build's lqr_30deg.ssd;
#   - `flexarm check` passes an installed FMU against its installed cross-check set;
#   - `flexarm report --quick` (when WITH_REPORT is 1 and python3-matplotlib is there) writes
#     report/index.html in the current folder with as many figures as it announces;
#   - the prefix moved elsewhere still runs (nothing of the first prefix is compiled in).
# Usage: install_tree_test.sh BUILD_DIR SOURCE_DIR VERSION WITH_REPORT
set -euo pipefail
build=$(cd "$1" && pwd) source=$(cd "$2" && pwd) version=$3 with_report=$4
work=$(mktemp -d /tmp/flexarm-install-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
prefix=$work/prefix data=$work/prefix/share/flexarm

cmake --install "$build" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log" >&2; fail "cmake --install"; }
for program in flexarm flexarm-model; do [ -x "$prefix/bin/$program" ] || fail "no bin/$program"; done
(cd "$build/fmus" && find . -name '*.fmu' | sort) >"$work/built_fmus"
(cd "$data/fmus" && find . -type f | sort) >"$work/installed_fmus"
diff "$work/built_fmus" "$work/installed_fmus" >&2 || fail "the installed FMUs are not the build's"
[ -s "$work/built_fmus" ] || fail "no FMUs in $build/fmus"
while read -r fmu; do cmp -s "$build/fmus/$fmu" "$data/fmus/$fmu" || fail "$fmu differs from the build's"; done <"$work/built_fmus"
for scenario in "$build"/scenarios/*.ssd "$build"/scenarios/*.ssp; do
  cmp -s "$scenario" "$data/scenarios/$(basename "$scenario")" || fail "scenarios/$(basename "$scenario") not installed"
done
[ -f "$data/crosscheck/FlexibleArm/FlexibleArm_ref.csv" ] || fail "no cross-check sets"
[ -f "$prefix/share/doc/flexarm/README.md" ] && [ -f "$prefix/share/doc/flexarm/docs/architecture.md" ] || fail "no docs"

# What git says of the source tree, independently of cmake/flexarm_build_version.cmake.
provenance="built outside git: no commit recorded"
if top=$(git -C "$source" rev-parse --show-toplevel 2>/dev/null) && [ "$(realpath "$top")" = "$(realpath "$source")" ]; then
  provenance="commit $(git -C "$source" rev-parse --short=12 HEAD)"
  [ -n "$(git -C "$source" status --porcelain --untracked-files=no)" ] && provenance+=", with uncommitted changes"
fi
expected="flexarm $version ($provenance)"

mkdir -p "$work/run"
cd "$work/run"
# traced PROGRAM ARGS...: runs it under strace and fails when a path of the source or build tree
# (the build is inside or beside the source) appears in any file system call.
traced() {
  local log=$work/strace.$$.$RANDOM
  strace -f -qq --seccomp-bpf -e trace=%file,%process -o "$log" "$@" || { echo "exit status $? of: $*" >&2; return 1; }
  if grep -F -e "\"$source" -e "\"$build" -e "\"$(dirname "$source")/shared" "$log" >"$log.hits"; then
    head -5 "$log.hits" >&2
    fail "$(basename "$1") ${2:-} reached into the source or build tree"
  fi
}
version_line=$("$prefix/bin/flexarm" --version)
traced "$prefix/bin/flexarm" --version >/dev/null
[ "$version_line" = "$expected" ] || fail "--version says '$version_line', expected '$expected' (rebuild after a commit or an edit)"
while read -r fmu; do
  tool=$(unzip -p "$data/fmus/$fmu" modelDescription.xml | sed -n 's/.*generationTool="\([^"]*\)".*/\1/p')
  [ "$tool" = "$expected" ] || fail "$fmu: generationTool '$tool', expected '$expected'"
done <"$work/installed_fmus"

traced "$prefix/bin/flexarm" run "$data/scenarios/lqr_30deg.ssp" -o installed.csv >/dev/null
(cd "$work" && "$build/tools/flexarm" run "$build/scenarios/lqr_30deg.ssd" -o built.csv >/dev/null)
cmp -s installed.csv "$work/built.csv" || fail "the installed lqr_30deg.ssp gives another CSV than the build's .ssd"
rows=$(($(wc -l <installed.csv) - 1))

traced "$prefix/bin/flexarm" check "$data/fmus/FlexibleArm.fmu" \
  --reference "$data/crosscheck/FlexibleArm/FlexibleArm_ref.csv" >check.txt || fail "flexarm check: $(tail -1 check.txt)"
traced "$prefix/bin/flexarm-model" --elements 8 --payload-mass 0.02 >model.txt

report="report: left out (no flexarm report in this build)"
if [ "$with_report" = 1 ]; then
  if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
    traced "$prefix/bin/flexarm" report --quick -j 2 >report.txt 2>&1 || { cat report.txt >&2; fail "flexarm report --quick"; }
    announced=$(sed -n 's/^wrote .*index.html: \([0-9]*\) figures.*/\1/p' report.txt)
    drawn=$(find report/figures -name '*.png' | wc -l)
    [ -f report/index.html ] && [ -n "$announced" ] && [ "$drawn" -eq "$announced" ] ||
      fail "report: $drawn figures in ./report/figures, $announced announced"
    report="report --quick: $drawn figures in ./report"
  else
    report="report: skipped (no python3-matplotlib for /usr/bin/python3)"
  fi
fi

# Relocated: the same tree under another prefix runs the same.
mv "$prefix" "$work/moved"
"$work/moved/bin/flexarm" run "$work/moved/share/flexarm/scenarios/lqr_30deg.ssd" -o moved.csv >/dev/null
cmp -s moved.csv "$work/built.csv" || fail "the moved prefix gives another CSV"
echo "PASS: $(wc -l <"$work/installed_fmus") FMUs, '$version_line', run $rows rows as built, check passed, $report, relocatable"
