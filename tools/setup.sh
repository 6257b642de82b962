#!/usr/bin/env bash
# flexarm set-up: installs the Debian packages the project needs (when run as root; otherwise
# prints the exact apt-get line), configures (warnings are errors) and builds what it runs, then
#   (default)   runs the default closed-loop scenario (LQR, 30 deg through the rig) and prints
#               its summary; the response is written to build/lqr_30deg.csv,
#   --test      builds the test suite on top of the same tree and runs it with ctest; it also
#               turns on the cross builds (FLEXARM_CROSS, docs/platforms.md): every FMU for win64
#               and aarch64-linux as well, the ARM master, and their tests under Wine and
#               qemu-user (it installs the mingw-w64 and aarch64 toolchains, wine64, qemu-user,
#               Debian's arm64 libxml2/libzip, and a deb-src line for SUNDIALS' source package),
#   --sanitize  builds with clang, AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer
#               coverage in build-sanitize/, runs the FMI API fuzzing of every FMU under the
#               sanitizers, then each libFuzzer target for --fuzz-seconds (default 30) from its
#               seed corpus; a crash fails and its input is left in build-sanitize/fuzz/.
#               --scope parsers: only the modelDescription and .ssd parsers' fuzz targets.
#               --core-from DIR: link the numerical core (model/, controllers/) uninstrumented
#               from the ordinary build in DIR (brought up to date first) instead of compiling
#               it again under the sanitizers; everything else is instrumented (CI: 5 min less).
#   --soak      the soak before a release (tools/soak.sh, docs/robustness.md; not in CI): builds
#               build/ and build-sanitize/ (as CI's sanitizer stage; --instrument-core: the core
#               too), then the API fuzzing at --api-calls per FMU (10^7) and every libFuzzer
#               target for --fuzz-seconds (3600) under ASan and UBSan, the memory test at --cycles
#               (10^5), the threads tests with --thread-systems (8) for --thread-seconds (10),
#               valgrind over every scenario (to --valgrind-stop S, default their stop time);
#               --stages LIST picks some of them.
# Options: --build-dir DIR (default: build/ or build-sanitize/ in the source tree), --jobs N,
#          --fuzz-seconds S, --scope all|parsers, --core-from DIR, and --soak's above.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="${FLEXARM_BUILD_DIR:-}"
fuzz_seconds=
scope=all
soak_options=()
instrument_core=0
core_from=
mode=run
jobs=$(nproc 2>/dev/null || echo 2)
while [ $# -gt 0 ]; do
  case "$1" in
    --test) mode=test ;;
    --sanitize) mode=sanitize ;;
    --soak) mode=soak ;;
    --instrument-core) instrument_core=1 ;;
    --fuzz-seconds) fuzz_seconds="$2"; shift ;;
    --api-calls|--cycles|--thread-systems|--thread-seconds|--valgrind-stop|--stages)
      [ $# -ge 2 ] || { echo "setup.sh: $1 needs a value" >&2; exit 2; }
      soak_options+=("$1" "$2"); shift ;;
    --scope) scope="$2"; shift
      case "$scope" in all|parsers) ;; *) echo "setup.sh: --scope is all or parsers, not '$scope'" >&2; exit 2 ;; esac ;;
    --core-from) core_from=$(cd "$2" 2>/dev/null && pwd) ||
                   { echo "setup.sh: --core-from needs an existing build folder, not '$2'" >&2; exit 2; }; shift ;;
    --build-dir) build="$2"; shift ;;
    --jobs) jobs="$2"; shift ;;
    -h|--help) sed -n '2,25p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
if [ -n "$core_from" ] && [ "$mode" != sanitize ]; then
  echo "setup.sh: --core-from goes with --sanitize (it names the ordinary build whose core the sanitizer build links)" >&2
  exit 2
fi
if { [ ${#soak_options[@]} -gt 0 ] || [ "$instrument_core" = 1 ]; } && [ "$mode" != soak ]; then
  echo "setup.sh: ${soak_options[0]:---instrument-core} goes with --soak" >&2
  exit 2
fi

packages=(cmake make g++ binutils pkg-config libeigen3-dev libsundials-dev libxml2-dev libxml2-utils libzip-dev
          libgtest-dev libgmock-dev libbenchmark-dev zip unzip valgrind zlib1g-dev)
# Open MPI: `mpirun -n K flexarm sweep` (the MPI build, FLEXARM_WITH_MPI); not for the sanitizer build.
[ "$mode" != sanitize ] && packages+=(libopenmpi-dev openmpi-bin)
# matplotlib for Debian's /usr/bin/python3: `flexarm report` draws its figures with it.
[ "$mode" != sanitize ] && packages+=(python3 python3-matplotlib)
# The sanitizer and fuzzing build needs clang and its runtime libraries (libFuzzer, ASan, UBSan).
[ "$mode" = sanitize ] || [ "$mode" = soak ] && packages+=(clang libclang-rt-14-dev)
# The install tests (tests/install) trace the installed program's file accesses.
[ "$mode" = test ] && packages+=(strace)
# The cross builds (test mode): toolchains, the programs that run their binaries, dpkg-dev for
# `apt-get source` (SUNDIALS, and libxml2 and libzip for the win64 master), the arm64 libraries the
# ARM master links (Debian multiarch) and the mingw-w64 zlib the win64 master links.
cross_packages=(g++-mingw-w64-x86-64-posix gcc-mingw-w64-x86-64-posix binutils-mingw-w64-x86-64
                g++-aarch64-linux-gnu binutils-aarch64-linux-gnu wine64 qemu-user dpkg-dev
                libxml2-dev:arm64 libzip-dev:arm64 libz-mingw-w64-dev)
[ "$mode" = test ] && packages+=("${cross_packages[@]}")
# The cross builds need arm64 packages beside the amd64 ones, and Debian's source packages (the
# SUNDIALS source, cmake/cross/fetch_debian_source.sh): set up once, as root.
if [ "$mode" = test ] && [ "$(id -u)" -eq 0 ]; then
  sources_changed=0
  if ! dpkg --print-foreign-architectures | grep -qx arm64; then
    dpkg --add-architecture arm64
    sources_changed=1
  fi
  if ! grep -rqsE "^(Types:.*deb-src|deb-src )" /etc/apt/sources.list /etc/apt/sources.list.d/; then
    printf '%s\n' "Types: deb-src" "URIs: http://deb.debian.org/debian" "Suites: bookworm bookworm-updates" \
      "Components: main" "Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg" \
      > /etc/apt/sources.list.d/flexarm-debian-src.sources
    sources_changed=1
  fi
  [ "$sources_changed" = 1 ] && DEBIAN_FRONTEND=noninteractive apt-get update -qq
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then
    echo "setup.sh: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  else
    echo "setup.sh: missing Debian packages; run as root:" >&2
    [ "$mode" = test ] && echo "  dpkg --add-architecture arm64   # and a deb-src line for the Debian archive" >&2
    echo "  apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
fi

# Coverage-instrumented ASan+UBSan build (clang) in $1 of the robustness and fuzz tests; the
# numerical core comes from $2 when given (--core-from), instrumented otherwise.
core_targets="flexarm_model flexarm_control flexarm_two_link flexarm_two_link_control"
configure_sanitizer_build() {
  CC=clang CXX=clang++ cmake -S "$root" -B "$1" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" \
    "-DCMAKE_C_FLAGS_RELEASE=-O1 -DNDEBUG" -DFLEXARM_SANITIZE=ON -DFLEXARM_FUZZ=ON "-DFLEXARM_PREBUILT_CORE_DIR=$2" \
    -DFLEXARM_BUILD_BENCHMARKS=OFF "-DFLEXARM_TEST_FOLDERS=robustness;fuzz" >/dev/null
}
# One configuration of the ordinary build for every mode, warnings as errors: the test command
# builds the suite on top of what the first command built and recompiles none of it.
# Release at -O2: optimised like a shipped FMU, without the debug information that doubles the
# compile time of the Eigen-heavy sources.
configure_build() {
  cmake -S "$root" -B "$1" -DFLEXARM_WERROR=ON -DFLEXARM_BUILD_TESTS=ON -DFLEXARM_BUILD_BENCHMARKS=ON \
    -DFLEXARM_WITH_MPI=ON -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" "-DCMAKE_C_FLAGS_RELEASE=-O2 -DNDEBUG" >/dev/null
}

if [ "$mode" = soak ]; then
  # Both trees: the sanitizer one as CI's (everything that meets outside data instrumented, the
  # numerical core linked from build/), or with --instrument-core the core too (far slower: the
  # two-link plant's and the LQR designs' Eigen code at -O1 under ASan, docs/robustness.md). Then
  # the stages (tools/soak.sh prints a line for each).
  build="${build:-$root/build}"
  configure_build "$build"
  cmake --build "$build" -j "$jobs" --target flexarm_product instance_cycles_memory_test concurrent_systems_test $core_targets
  sanitize_core=$build
  [ "$instrument_core" = 1 ] && sanitize_core=
  configure_sanitizer_build "$root/build-sanitize" "$sanitize_core"
  fuzz_programs=$(cmake --build "$root/build-sanitize" --target help | sed -n 's/^\.\.\. \(fuzz_[a-z_]*\)$/\1/p')
  cmake --build "$root/build-sanitize" -j "$jobs" --target fmu_api_fuzz_test $fuzz_programs
  exec "$root/tools/soak.sh" --build "$build" --sanitize-build "$root/build-sanitize" --jobs "$jobs" \
    ${fuzz_seconds:+--fuzz-seconds "$fuzz_seconds"} "${soak_options[@]}"
fi

fuzz_seconds=${fuzz_seconds:-30}
if [ "$mode" = sanitize ]; then
  build="${build:-$root/build-sanitize}"
  # What the chosen scope needs, not the whole suite (the ordinary build runs that): --scope all
  # is the FMI API fuzzing of every packaged FMU and the three libFuzzer targets; --scope parsers
  # only the description and .ssd parsers' targets, which do not need the Eigen-heavy model and
  # controllers (CI's 2-core budget).
  # The prebuilt core must match the sources: its own build brings it up to date (a no-op when it is).
  [ -n "$core_from" ] && cmake --build "$core_from" -j "$jobs" --target $core_targets >/dev/null
  configure_sanitizer_build "$build" "$core_from"
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  if [ "$scope" = all ]; then
    cmake --build "$build" -j "$jobs" --target fmu_api_fuzz_test fuzz_model_description fuzz_ssd_reader fuzz_fmu_state
    (cd "$build" && ctest -j "$jobs" --output-on-failure --timeout 900)
    "$root/tests/fuzz/run_fuzzers.sh" "$build/tests/fuzz" "$root/tests/fuzz" "$fuzz_seconds" "$build/fuzz" \
      model_description ssd_reader fmu_state
  else
    cmake --build "$build" -j "$jobs" --target fuzz_model_description fuzz_ssd_reader
    "$root/tests/fuzz/run_fuzzers.sh" "$build/tests/fuzz" "$root/tests/fuzz" "$fuzz_seconds" "$build/fuzz" \
      model_description ssd_reader
  fi
  exit 0
fi

build="${build:-$root/build}"
# The first command builds only what it runs (flexarm_product: the FMUs, the programs, the
# cross-check sets); the benchmarks are built on request (cmake --build build --target benchmarks).
configure_build "$build"

if [ "$mode" = test ]; then
  # The cross builds and their tests come with the suite (the first command leaves the setting as
  # it is, so that it rebuilds nothing).
  cmake -S "$root" -B "$build" -DFLEXARM_CROSS=ON >/dev/null
  cmake --build "$build" -j "$jobs"
  cd "$build"
  ctest -j "$jobs" --output-on-failure --timeout 600
else
  cmake --build "$build" -j "$jobs" --target flexarm_product
  cd "$build"
  echo "FMUs: $(ls fmus/*.fmu | tr '\n' ' ')"
  ./tools/flexarm run scenarios/lqr_30deg.ssd
fi
