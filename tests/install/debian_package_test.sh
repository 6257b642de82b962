#!/usr/bin/env bash
# The Debian package: `cpack -G DEB` from the build folder into a temporary folder, then its
# control fields and its contents. Asserted:
#   - Package flexarm, Version VERSION, Architecture the machine's (dpkg --print-architecture);
#   - Depends names libxml2 and libzip4 (what the master links), libopenmpi3 exactly when the build
#     has FLEXARM_WITH_MPI, and no development package; Recommends python3-matplotlib;
#   - its files are those `cmake --install` puts under a prefix, moved to /usr: the same list;
#   - unpacked (dpkg-deb -x, no installation), its flexarm runs
#     usr/share/flexarm/scenarios/lqr_30deg.ssp and writes every row (2.5 s at 1 ms: 2501).
# Installing it with apt on a clean Debian 12 is the release check in docs/robustness.md, run by
# hand (it needs the Debian mirror).
# Usage: debian_package_test.sh BUILD_DIR VERSION WITH_MPI
set -euo pipefail
build=$(cd "$1" && pwd) version=$2 with_mpi=$3
work=$(mktemp -d /tmp/flexarm-deb-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

(cd "$build" && cpack -G DEB -B "$work/package" >"$work/cpack.log" 2>&1) || { tail -20 "$work/cpack.log" >&2; fail "cpack -G DEB"; }
architecture=$(dpkg --print-architecture)
deb=$work/package/flexarm_${version}_${architecture}.deb
[ -f "$deb" ] || fail "no $(basename "$deb") in $(ls "$work/package")"
field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = flexarm ] && [ "$(field Version)" = "$version" ] && [ "$(field Architecture)" = "$architecture" ] ||
  fail "control: $(field Package) $(field Version) $(field Architecture)"
depends=$(field Depends)
has() { tr ',' '\n' <<<"$depends" | sed 's/^ *//; s/ .*//' | grep -qx "$1"; }
for package in libxml2 libzip4 libstdc++6 libc6; do has "$package" || fail "Depends lacks $package: $depends"; done
if [ "$with_mpi" = 1 ]; then has libopenmpi3 || fail "an MPI build that does not depend on libopenmpi3: $depends"
else has libopenmpi3 && fail "a build without MPI that depends on libopenmpi3: $depends"; fi
tr ',' '\n' <<<"$depends" | grep -q -- '-dev' && fail "Depends names a development package: $depends"
field Recommends | tr ',' '\n' | sed 's/^ *//; s/ .*//' | grep -qx python3-matplotlib || fail "Recommends: $(field Recommends)"

cmake --install "$build" --prefix "$work/prefix" >/dev/null
(cd "$work/prefix" && find . -type f | sed 's|^\./|./usr/|' | sort) >"$work/installed"
dpkg-deb -c "$deb" | awk '$1 !~ /^d/ {print $6}' | sort >"$work/packaged"
diff "$work/installed" "$work/packaged" >&2 || fail "the package's files are not the install tree's"

dpkg-deb -x "$deb" "$work/root"
mkdir "$work/run" && cd "$work/run"
"$work/root/usr/bin/flexarm" run "$work/root/usr/share/flexarm/scenarios/lqr_30deg.ssp" >/dev/null
rows=$(($(wc -l <lqr_30deg.csv) - 1))
# The scenario's 2.5 s at its output interval of 1 ms, t = 0 included.
[ "$rows" -eq 2501 ] || fail "lqr_30deg.csv holds $rows rows, expected 2501"
echo "PASS: $(basename "$deb") $(du -k "$deb" | cut -f1) kB, $(wc -l <"$work/packaged") files as installed," \
     "Depends: $depends; Recommends: $(field Recommends); unpacked, it ran lqr_30deg.ssp ($rows rows)"
