#!/usr/bin/env bash
# fetch_debian_source.sh DEV_PACKAGE SOURCE_PACKAGE DEST [VERSION_GLOB]: unpacks Debian's source
# package of the library the host builds against (the source version of the installed
# DEV_PACKAGE, Debian's patches applied) into DEST, so that a cross build runs the same code as the
# host build. With VERSION_GLOB, any other version is refused. Needs a deb-src line for the Debian
# archive (tools/setup.sh --test adds it) and dpkg-dev.
set -euo pipefail
dev_package=$1 source_package=$2 dest=$3 version_glob=${4:-*}
version=$(dpkg-query -W -f='${source:Version}' "$dev_package:$(dpkg --print-architecture)" 2>/dev/null) ||
  { echo "fetch_debian_source: $dev_package is not installed (tools/setup.sh installs it)" >&2; exit 1; }
# shellcheck disable=SC2254
case "$version" in
  $version_glob) ;;
  *) echo "fetch_debian_source: host $source_package is $version; the cross build is set up for $version_glob" >&2; exit 1 ;;
esac
work=$(mktemp -d "${TMPDIR:-/tmp}/flexarm-$source_package-XXXXXX")
trap 'rm -rf "$work"' EXIT
(cd "$work" && apt-get source -qq --only-source "$source_package=$version" 2>&1 | grep -v "^W: Download is performed unsandboxed" >&2 || true)
tree=$(find "$work" -mindepth 1 -maxdepth 1 -type d -name "$source_package-*" | head -1)
if [ -z "$tree" ] || [ ! -f "$tree/CMakeLists.txt" ]; then
  echo "fetch_debian_source: apt-get source $source_package=$version gave no source tree (is there a deb-src line?)" >&2
  exit 1
fi
rm -rf "$dest"
mkdir -p "$(dirname "$dest")"
mv "$tree" "$dest"
echo "$version" > "$dest/DEBIAN_SOURCE_VERSION"
echo "fetch_debian_source: Debian source $source_package $version in $dest"
