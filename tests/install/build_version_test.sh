#!/usr/bin/env bash
# cmake/flexarm_build_version.cmake on three source trees made here: the top of a git work tree at
# a commit (the text names that commit, as `git rev-parse --short=12 HEAD` gives it), the same tree
# with a tracked file changed (", with uncommitted changes"), and a folder inside that work tree
# but not its top, like a source archive unpacked into another repository ("built outside git").
# The file is rewritten only when its text changes (its modification time says so).
# Usage: build_version_test.sh SCRIPT
set -euo pipefail
script=$1
work=$(mktemp -d /tmp/flexarm-version-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
stamp() {  # stamp SOURCE_DIR OUTPUT: the text the generated file returns
  cmake -DSOURCE_DIR="$1" -DVERSION=1.2.3 -DOUTPUT="$2" -P "$script"
  sed -n 's/.*return "\(.*\)";.*/\1/p' "$2"
}

repo=$work/repo
mkdir -p "$repo/sub"
git -C "$repo" init -q
echo one >"$repo/tracked.txt"
git -C "$repo" add tracked.txt
git -C "$repo" -c user.name=test -c user.email=test@example.org commit -q -m one
commit=$(git -C "$repo" rev-parse HEAD)

text=$(stamp "$repo" "$work/at_commit.cpp")
[ "$text" = "1.2.3 (commit ${commit:0:12})" ] || fail "at a commit: '$text', expected '1.2.3 (commit ${commit:0:12})'"
touch -d '2000-01-01' "$work/at_commit.cpp"
stamp "$repo" "$work/at_commit.cpp" >/dev/null
[ "$(stat -c %Y "$work/at_commit.cpp")" = "$(date -d 2000-01-01 +%s)" ] || fail "an unchanged text rewrote the file"

echo two >"$repo/tracked.txt"
text=$(stamp "$repo" "$work/changed.cpp")
[ "$text" = "1.2.3 (commit ${commit:0:12}, with uncommitted changes)" ] || fail "changed tree: '$text'"

text=$(stamp "$repo/sub" "$work/inside.cpp")
[ "$text" = "1.2.3 (built outside git: no commit recorded)" ] || fail "below the top of a work tree: '$text'"
mkdir "$work/plain"
text=$(stamp "$work/plain" "$work/plain.cpp")
[ "$text" = "1.2.3 (built outside git: no commit recorded)" ] || fail "outside any work tree: '$text'"
echo "PASS: at a commit, with uncommitted changes, below the top of a work tree and outside git"
