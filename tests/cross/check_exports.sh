#!/usr/bin/env bash
# check_exports.sh PLATFORM BINARY EXPECTED: a cross-built FMU binary exports exactly the functions
# listed in EXPECTED, one a line (fmi2_co_simulation_functions.txt: the FMI 2.0 common and
# co-simulation functions of sections 2.1 and 4.2; fmi3_functions.txt: every function of FMI 3.0's
# fmi3Functions.h, which an FMI 3.0 binary must all define, section 2.5) and needs no shared library
# but the system's own: libstdc++, libgcc, winpthread and SUNDIALS are linked statically
# (cmake/flexarm_fmu.cmake).
#   win64, x86_64-windows  the DLL's export table (x86_64-w64-mingw32-objdump -p) and its imported DLLs
#   aarch64-linux          the defined dynamic symbols (aarch64-linux-gnu-readelf --dyn-syms) and NEEDED
set -euo pipefail
platform=$1 binary=$2 expected=$3
[ -f "$binary" ] || { echo "FAIL: $binary does not exist"; exit 1; }
case "$platform" in
  win64|x86_64-windows)
    dump=$(x86_64-w64-mingw32-objdump -p "$binary")
    # The name table: "[   0] fmi2CancelStep" lines after "[Ordinal/Name Pointer] Table".
    exported=$(sed -n '/\[Ordinal\/Name Pointer\] Table/,/^$/p' <<<"$dump" | sed -n 's/^\s*\[\s*[0-9]*\]\s*\(\S*\)$/\1/p' | sort)
    needed=$(sed -n 's/^\s*DLL Name: //p' <<<"$dump" | tr 'A-Z' 'a-z' | sort -u)
    allowed='^(kernel32\.dll|msvcrt\.dll)$'
    ;;
  aarch64-linux)
    # Defined (Ndx not UND) GLOBAL or WEAK symbols of the dynamic symbol table.
    exported=$(aarch64-linux-gnu-readelf --dyn-syms -W "$binary" |
               awk '$5 == "GLOBAL" || $5 == "WEAK" { if ($7 != "UND") print $8 }' | sed 's/@.*//' | sort)
    needed=$(aarch64-linux-gnu-readelf -d -W "$binary" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | sort -u)
    allowed='^(libc\.so\.6|libm\.so\.6|ld-linux-aarch64\.so\.1)$'
    ;;
  *) echo "check_exports.sh: unknown platform '$platform'" >&2; exit 2 ;;
esac
status=0
if ! difference=$(diff <(sort "$expected") <(printf '%s\n' "$exported" | sed '/^$/d')); then
  echo "FAIL: $binary exports other symbols than the functions of $(basename "$expected") ('<' missing, '>' extra):"
  echo "$difference"
  status=1
fi
unexpected=$(printf '%s\n' "$needed" | sed '/^$/d' | grep -Ev "$allowed" || true)
if [ -n "$unexpected" ]; then
  echo "FAIL: $binary needs shared libraries beyond the system's: $unexpected"
  status=1
fi
[ $status -eq 0 ] && echo "ok: $binary exports the $(wc -l <"$expected") functions of $(basename "$expected") only; needs $(printf '%s ' $needed)"
exit $status
