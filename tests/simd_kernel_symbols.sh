#!/usr/bin/env bash
# The ctest simd_kernel_symbols (cmake/simd_kernel_checks.cmake says why):
#   simd_kernel_symbols.sh NM CXXFILT TARGET=OBJECT... --libraries KERNEL_SOURCES LIBRARY...
# Fails when an object compiled for TARGET (sse4, avx2, avx512) defines an external symbol, weak
# (W, V, u) or not, outside TARGET's world: a name that mentions neither phong::simd::TARGET::
# nor phong::raster::TARGET::. The linker may keep such a copy for every file of the program.
# Fails too when a member of a LIBRARY that is not one of the KERNEL_SOURCES (comma-separated
# file names: the kernels' members) defines a symbol in any TARGET's world: the world is a
# target's only because nothing else defines in it.
set -euo pipefail

nm=$1
cxxfilt=$2
shift 2
pairs=()
while (($#)) && [[ $1 != --libraries ]]; do
  pairs+=("$1")
  shift
done
usage="usage: $0 NM CXXFILT TARGET=OBJECT... --libraries KERNEL_SOURCES LIBRARY..."
(($# >= 2)) || { echo "$usage" >&2; exit 2; }
shift
kernel_sources=$1
shift
libraries=("$@")

# The one symbol allowed outside every world: DW.ref.__gxx_personality_v0, a weak hidden data
# word (no code) that every object with exception tables defines alike, the address of the C++
# personality routine for the unwinder; whichever object's copy is kept holds that address.
harmless='^DW[.]ref[.]__gxx_personality_v0$'

# AddressSanitizer's one-byte ODR indicator of a global X, __odr_asan.X (GCC) or
# __odr_asan_gen_X (Clang), is data defined where X is defined: it is taken as X itself.
instrumented='s/(^|[ \t:])__odr_asan(\.|_gen_)_Z/\1_Z/'

# nm's "address type name" as "type<TAB>name", names demangled.
symbols() {
  "$nm" --defined-only --extern-only "$@" | sed -E 's/^[0-9a-fA-F]* *([A-Za-z?]) /\1\t/' |
    sed -E "$instrumented" | "$cxxfilt"
}

failed=0
targets=()
for pair in "${pairs[@]}"; do
  target=${pair%%=*}
  targets+=("$target")
  world="phong::(simd|raster)::${target}::"
  IFS=';' read -ra objects <<<"${pair#*=}"
  for object in "${objects[@]}"; do
    listed=$(symbols "$object")
    # The entry points are in the world: none found means nm did not read the object (an LTO
    # object, a wrong nm), not that it is clean.
    if ! cut -f2- <<<"$listed" | grep -qE "$world"; then
      echo "FAIL $object: no symbol in ${world%::} found; nm read nothing to check"
      failed=1
      continue
    fi
    outside=$(awk -F'\t' -v world="$world" -v harmless="$harmless" \
                  '$2 !~ world && $2 !~ harmless { print "  " $1 " " $2 }' <<<"$listed")
    if [[ -n $outside ]]; then
      echo "FAIL $object ($target) defines $(wc -l <<<"$outside") symbol(s) outside ${world%::}:"
      echo "$outside"
      failed=1
    else
      echo "ok   $object ($target)"
    fi
  done
done

# The other direction, in the libraries: nm -A gives "library:member:address type name".
any_world="phong::(simd|raster)::($(IFS='|'; echo "${targets[*]}"))::"
for library in "${libraries[@]}"; do
  report=$("$nm" -A --defined-only --extern-only "$library" | sed -E "$instrumented" | "$cxxfilt" |
           awk -v library="$library:" -v kernels=",$kernel_sources," -v world="$any_world" '
             index($0, library) == 1 {
               rest = substr($0, length(library) + 1)
               member = substr(rest, 1, index(rest, ":") - 1)
               line = substr(rest, length(member) + 2)
               sub(/^[0-9a-fA-F]* */, "", line)
               if (index(kernels, "," substr(member, 1, length(member) - 2) ",")) { kernel = 1; next }
               if (substr(line, 3) ~ world) print "  " member ": " line
             }
             END { if (!kernel) print "  (no kernel member found: the archive was not read)" }')
  if [[ -n $report ]]; then
    echo "FAIL $library: members other than the kernels define symbols in a target's world:"
    echo "$report"
    failed=1
  else
    echo "ok   $library (no other member defines a target's symbols)"
  fi
done

exit "$failed"
