#!/usr/bin/env bash
# check_cm4.sh SOURCE_DIR BUILD_DIR — the Cortex-M4F check behind CTest's cross.cm4_symbols.
#
# Cross-compiles tests/cross/paper_controller_cm4.cpp (the float paper-shaped controller) with
# cmake/arm-none-eabi-cm4.cmake in MinSizeRel, as the arm-cm4 preset does, then:
#  1. fails if the linked image contains heap, exception or double-precision symbols: malloc,
#     free, calloc, realloc and their _r variants, operator new/delete (_Znw*, _Zna*, _Zdl*,
#     _Zda*), __cxa_throw, __cxa_allocate_exception, __gxx_personality_v0, and any __aeabi_d*
#     (soft-float double helpers, __aeabi_d2f included) or __aeabi_f2d;
#  2. prints the image's size and the controller's own code and data (the symbols of
#     cm4_controller::, paper_shaped:: and tsk:: that survived --gc-sections), ending with
#       cm4 controller text=<bytes> data=<bytes> bss=<bytes>
# A missing arm-none-eabi toolchain is a failure, not a skip: CI installs it.
# CMAKE may name the cmake executable (CTest passes its own).
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: $0 SOURCE_DIR BUILD_DIR" >&2
  exit 2
fi
src=$(cd "$1" && pwd)
build=$2
cmake_bin=${CMAKE:-cmake}

fail() {
  echo "cm4 check FAILED: $*" >&2
  exit 1
}

for tool in arm-none-eabi-g++ arm-none-eabi-nm arm-none-eabi-size arm-none-eabi-objdump; do
  command -v "$tool" >/dev/null 2>&1 ||
    fail "$tool not found; install gcc-arm-none-eabi, libnewlib-arm-none-eabi and" \
      "libstdc++-arm-none-eabi-newlib (apt-get install gcc-arm-none-eabi" \
      "libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib)"
done
command -v ninja >/dev/null 2>&1 || fail "ninja not found"

"$cmake_bin" -S "$src" -B "$build" -G Ninja \
  -DCMAKE_TOOLCHAIN_FILE="$src/cmake/arm-none-eabi-cm4.cmake" \
  -DCMAKE_BUILD_TYPE=MinSizeRel >/dev/null ||
  fail "configuring the cross build in $build"
"$cmake_bin" --build "$build" --target paper_controller_cm4 || fail "building paper_controller_cm4"

elf="$build/tests/cross/paper_controller_cm4.elf"
[[ -f "$elf" ]] || fail "$elf was not produced"

# ---- 1. forbidden symbols ----------------------------------------------------------------------
forbidden='^(malloc|free|calloc|realloc|_malloc_r|_free_r|_calloc_r|_realloc_r|__cxa_throw'
forbidden+='|__cxa_allocate_exception|__gxx_personality_v0|__aeabi_f2d|__aeabi_d.*'
forbidden+='|_Znw.*|_Zna.*|_Zdl.*|_Zda.*)$'
# Mangled names (no -C), defined or undefined; the name is the last field.
found=$(arm-none-eabi-nm "$elf" | awk '{ print $NF }' | grep -E "$forbidden" | sort -u || true)
if [[ -n "$found" ]]; then
  echo "forbidden symbols in $elf:" >&2
  while read -r symbol; do echo "  $symbol" >&2; done <<<"$found"
  echo "(see $build/tests/cross/paper_controller_cm4.map for what pulled them in)" >&2
  fail "heap, exception or double-precision code linked into the Cortex-M4F image"
fi
echo "cm4 symbols: none of malloc/free/new/delete/exceptions/__aeabi_d*/__aeabi_f2d linked"

# ---- 2. sizes ----------------------------------------------------------------------------------
echo "image:"
arm-none-eabi-size "$elf"
obj=$(find "$build/tests/cross" -name 'paper_controller_cm4.cpp.obj' -o -name 'paper_controller_cm4.cpp.o' | head -n 1)
if [[ -n "$obj" ]]; then
  echo "object file (before --gc-sections):"
  arm-none-eabi-size "$obj"
fi

echo "controller symbols in the image:"
# objdump -t: "<addr> <flags> <section>\t<size> <name>"; Berkeley size counts .rodata as text.
arm-none-eabi-objdump -t -C "$elf" | awk -F '\t' '
  function hex(s,   i, v) {
    v = 0
    for (i = 1; i <= length(s); i++) v = v * 16 + index("0123456789abcdef", tolower(substr(s, i, 1))) - 1
    return v
  }
  NF >= 2 {
    n = split($1, left, " "); section = left[n]
    size = hex(substr($2, 1, index($2, " ") - 1))
    name = substr($2, index($2, " ") + 1)
    if (size == 0 || name !~ /(^|[^A-Za-z0-9_])(cm4_controller|paper_shaped|tsk)::/) next
    if (section ~ /^\.(text|rodata)/) text += size
    else if (section ~ /^\.data/) data += size
    else if (section ~ /^\.bss/ || section == "*COM*") bss += size
    else next
    printf "  %6d %-8s %s\n", size, section, name
  }
  END { printf "cm4 controller text=%d data=%d bss=%d\n", text, data, bss }'
