#!/usr/bin/env bash
# fetch_sundials_source.sh DEST: unpacks Debian's source package of the SUNDIALS the host builds
# against (the version of the installed libsundials-dev, Debian's patches applied) into DEST, so
# that every cross-built FMU runs the same CVODE as the linux64 one. Needs a deb-src line for the
# Debian archive (tools/setup.sh --cross adds it) and dpkg-dev; downloads about 15 MB.
set -euo pipefail
dest=$1
version=$(dpkg-query -W -f='${source:Version}' libsundials-dev 2>/dev/null) ||
  { echo "fetch_sundials_source: libsundials-dev is not installed (tools/setup.sh installs it)" >&2; exit 1; }
case "$version" in
  6.4.*) ;;
  *) echo "fetch_sundials_source: host SUNDIALS is $version; the cross build is set up for 6.4.x" >&2; exit 1 ;;
esac
work=$(mktemp -d "${TMPDIR:-/tmp}/flexarm-sundials-XXXXXX")
trap 'rm -rf "$work"' EXIT
(cd "$work" && apt-get source -qq --only-source "sundials=$version" 2>&1 | grep -v "^W: Download is performed unsandboxed" >&2 || true)
tree=$(find "$work" -mindepth 1 -maxdepth 1 -type d -name 'sundials-*' | head -1)
if [ -z "$tree" ] || [ ! -f "$tree/CMakeLists.txt" ]; then
  echo "fetch_sundials_source: apt-get source sundials=$version gave no source tree (is there a deb-src line?)" >&2
  exit 1
fi
rm -rf "$dest"
mkdir -p "$(dirname "$dest")"
mv "$tree" "$dest"
echo "$version" > "$dest/DEBIAN_SOURCE_VERSION"
echo "fetch_sundials_source: Debian source sundials $version in $dest"
