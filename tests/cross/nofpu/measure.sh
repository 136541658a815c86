#!/usr/bin/env bash
# measure.sh TARGET BUILD_DIR [CHECKER] — the paper-shaped controller, soft-float float against
# tsk::q16_16, on an emulated microcontroller without an FPU.
#
# TARGET is rv32imc (riscv64-unknown-elf-gcc + picolibc, qemu-system-riscv32 -M virt, the
# ESP32-C3's instruction set) or cm0 (arm-none-eabi-gcc -mcpu=cortex-m0 + newlib-nano,
# qemu-system-arm -M microbit, an nRF51). Both compiled -O2, no exceptions, no RTTI. For each
# scalar it builds
#   measure_<scalar>.elf  (measure_main.cpp + controller.cpp), run under QEMU -icount shift=0:
#                         instructions per evaluation (step minus empty step, over 4096
#                         inputs), the stack of one evaluation, every 16th output;
#   size_<scalar>.elf     (size_main.cpp + controller.cpp) and base_<scalar>.elf (the same with
#                         baseline.cpp): code = text + data of size minus base (the engine, its
#                         tables and the libgcc helpers it pulls in), RAM = data + bss of size
#                         minus base, plus the stack of one evaluation;
# then
#   1. fails if size_q16_16.elf holds floating-point helpers (soft-float or double: __addsf3,
#      __mulsf3, __divsf3, __aeabi_f*, __aeabi_d*, ...), heap or exception symbols;
#   2. with CHECKER (check_outputs, built on the host), fails if an output is off double by more
#      than its bound (the derived bound for Q16.16, docs/tsk.md; 1e-3 duty-% for float);
#   3. fails if the Q16.16 controller takes more than 1/4 of float's instructions, more than
#      4096 code bytes or more than 1024 RAM bytes.
# The last line is
#   <target> float: instructions=<n> code=<n> ram=<n> | q16_16: instructions=<n> code=<n> ram=<n>
# A missing toolchain or QEMU is a failure, not a skip: scripts/install-deps.sh installs them.
set -euo pipefail

if [[ $# -lt 2 || $# -gt 3 ]]; then
  echo "usage: $0 rv32imc|cm0 BUILD_DIR [CHECKER]" >&2
  exit 2
fi
target=$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../../.." && pwd)
mkdir -p "$2"
build=$(cd "$2" && pwd)
checker=${3:-}

fail() {
  echo "$target measurement FAILED: $*" >&2
  exit 1
}

case "$target" in
  rv32imc)
    prefix=riscv64-unknown-elf-
    packages="gcc-riscv64-unknown-elf picolibc-riscv64-unknown-elf libstdc++-arm-none-eabi-newlib qemu-system-misc"
    # Debian ships no C++ library for riscv64-unknown-elf. The controller needs only
    # libstdc++'s header-only parts (<cstdint>, <limits>, <cmath>'s declarations), so it
    # borrows the headers configured for bare-metal newlib (arm-none-eabi's, 32-bit, no OS);
    # nothing of libstdc++ is linked.
    stdcxx=$(ls -d /usr/include/newlib/c++/* 2>/dev/null | sort -V | tail -n 1 || true)
    [[ -n "$stdcxx" ]] || fail "no libstdc++ headers in /usr/include/newlib/c++; install $packages"
    # _zicsr for the csrr that reads minstret; the libraries come from the rv32im multilib.
    cflags=(-march=rv32imc_zicsr -mabi=ilp32 --specs=picolibc.specs)
    cxxflags=("${cflags[@]}" -isystem "$stdcxx" -isystem "$stdcxx/arm-none-eabi/thumb/v6-m/nofp")
    memory=(-Wl,--defsym=__flash=0x80000000 -Wl,--defsym=__flash_size=0x100000
      -Wl,--defsym=__ram=0x80100000 -Wl,--defsym=__ram_size=0x100000)
    ldflags=(-march=rv32imc -mabi=ilp32 --specs=picolibc.specs "${memory[@]}" -Wl,--gc-sections)
    measure_ld=(--oslib=semihost --crt0=semihost -DPICOLIBC_INTEGER_PRINTF_SCANF)
    size_ld=(--crt0=minimal --oslib=dummyhost)
    startup=()
    qemu=(qemu-system-riscv32 -M virt -bios none)
    ;;
  cm0)
    prefix=arm-none-eabi-
    packages="gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm"
    cflags=(-mcpu=cortex-m0 -mthumb -mfloat-abi=soft)
    cxxflags=("${cflags[@]}")
    ldflags=("${cflags[@]}" -nostartfiles -T "$here/nrf51.ld" -Wl,--gc-sections --specs=nano.specs)
    measure_ld=(--specs=rdimon.specs)
    size_ld=(--specs=nosys.specs)
    startup=(startup.o)
    qemu=(qemu-system-arm -M microbit)
    ;;
  *) fail "unknown target '$target' (rv32imc or cm0)" ;;
esac
for tool in "${prefix}gcc" "${prefix}g++" "${prefix}nm" "${prefix}size" "${qemu[0]}"; do
  command -v "$tool" >/dev/null 2>&1 || fail "$tool not found; install $packages"
done

warnings=(-Wall -Wextra -Wpedantic -Werror -Wshadow -Wconversion -Wdouble-promotion
  -Wold-style-cast -Wcast-align -Wnull-dereference -Wimplicit-fallthrough)
cxxflags+=(-O2 -std=c++17 -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti
  -fno-threadsafe-statics "${warnings[@]}" -I"$root/src" -I"$root/tests/support" -I"$here")

cd "$build"
rm -f ./*.o ./*.elf
if [[ "$target" == cm0 ]]; then
  "${prefix}gcc" "${cflags[@]}" -O2 -ffunction-sections -Wall -Wextra -Werror \
    -c "$here/startup_cm0.c" -o startup.o
fi

declare -A instructions code ram
for scalar in float q16_16; do
  fixed=$([[ $scalar == q16_16 ]] && echo 1 || echo 0)
  for unit in controller baseline measure_main size_main; do
    "${prefix}g++" "${cxxflags[@]}" -DPAPER_SCALAR_FIXED=$fixed -c "$here/$unit.cpp" \
      -o "${unit}_$scalar.o" || fail "compiling $unit.cpp for $scalar"
  done
  link() {  # link OUT LIBS... OBJECTS...
    local out=$1
    shift
    "${prefix}gcc" "${ldflags[@]}" "$@" -Wl,-Map="${out%.elf}.map" -o "$out" ||
      fail "linking $out"
  }
  link "measure_$scalar.elf" "${measure_ld[@]}" "${startup[@]}" "measure_main_$scalar.o" \
    "controller_$scalar.o"
  link "size_$scalar.elf" "${size_ld[@]}" "${startup[@]}" "size_main_$scalar.o" "controller_$scalar.o"
  link "base_$scalar.elf" "${size_ld[@]}" "${startup[@]}" "size_main_$scalar.o" "baseline_$scalar.o"
done

# ---- 1. forbidden symbols in the fixed-point controller -----------------------------------------
forbidden='^(malloc|free|calloc|realloc|_malloc_r|_free_r|_sbrk|_sbrk_r|__cxa_throw'
forbidden+='|__cxa_allocate_exception|__gxx_personality_v0|_Znw.*|_Zna.*|_Zdl.*|_Zda.*'
forbidden+='|__aeabi_[fd].*|__aeabi_[iu]?[il]2[fd]|__aeabi_[fd]2.*'
forbidden+='|__(add|sub|mul|div|neg)[sdt]f3|__(lt|le|gt|ge|eq|ne|unord|cmp)[sdt]f2'
forbidden+='|__fix(uns)?[sdt]f[sdt]i|__float(un)?[sdt]i[sdt]f|__extend[sdt]f[sdt]f2'
forbidden+='|__trunc[sdt]f[sdt]f2)$'
found=$("${prefix}nm" size_q16_16.elf | awk '{ print $NF }' | grep -E "$forbidden" | sort -u || true)
if [[ -n "$found" ]]; then
  echo "forbidden symbols in size_q16_16.elf (see $build/size_q16_16.map):" >&2
  echo "$found" | sed 's/^/  /' >&2
  fail "floating-point, heap or exception code in the fixed-point controller"
fi
float_helpers=$("${prefix}nm" size_float.elf | awk '{ print $NF }' | grep -E "$forbidden" |
  sort -u | tr '\n' ' ')
echo "$target q16_16 symbols: no floating-point, heap or exception code (size_q16_16.elf)"
echo "$target float controller links: $float_helpers"

# ---- 2. run under QEMU, check the outputs --------------------------------------------------------
value() { sed -n "s/.*\b$1=\([0-9]*\).*/\1/p" <<<"$2" | head -n 1; }
for scalar in float q16_16; do
  out=$(timeout 120 "${qemu[@]}" -nographic -monitor none \
    -semihosting-config enable=on,target=native -icount shift=0 -kernel "measure_$scalar.elf" \
    2>&1) || { echo "$out" >&2; fail "QEMU run of measure_$scalar.elf failed"; }
  printf '%s\n' "$out" >"measure_$scalar.out"
  known_instr=$(value known_loop_instructions "$out")
  known_ticks=$(value known_loop_ticks "$out")
  step_ticks=$(value step_ticks "$out")
  base_ticks=$(value base_ticks "$out")
  stack=$(value stack_bytes "$out")
  evaluations=$(value evaluations "$out")
  status=$(value status_bits "$out")
  for v in known_instr known_ticks step_ticks base_ticks stack evaluations status; do
    [[ -n "${!v}" ]] || { echo "$out" >&2; fail "no $v in the output of measure_$scalar.elf"; }
  done
  [[ "$status" == 0 ]] || fail "$scalar: an evaluation returned a status other than Ok"
  [[ "$known_ticks" -gt 0 ]] || fail "$scalar: the counter did not count"
  # instructions = ticks · known_instr / known_ticks (1 on RISC-V, about 62.5 on the micro:bit)
  instructions[$scalar]=$(( ((step_ticks - base_ticks) * known_instr + known_ticks * evaluations / 2)
                            / (known_ticks * evaluations) ))
  echo "$target $scalar: $((step_ticks - base_ticks)) ticks over $evaluations evaluations," \
    "$(awk -v a="$known_instr" -v b="$known_ticks" 'BEGIN { printf "%.2f", a / b }') instructions per tick; stack of one evaluation $stack bytes"
  if [[ -n "$checker" ]]; then
    "$checker" <"measure_$scalar.out" || fail "$scalar outputs differ from double beyond the bound"
  fi

  sizes() { "${prefix}size" -A "$1" | awk '
    $1 ~ /^\.(text|rodata|srodata|init|fini|init_array|fini_array|isr_vector)/ { t += $2 }
    $1 ~ /^\.(data|sdata|tdata)/ { t += $2; r += $2 }
    $1 ~ /^\.(bss|sbss|tbss)/ { r += $2 }
    END { print t, r }'; }
  read -r size_text size_ram < <(sizes "size_$scalar.elf")
  read -r base_text base_ram < <(sizes "base_$scalar.elf")
  code[$scalar]=$((size_text - base_text))
  ram[$scalar]=$((size_ram - base_ram + stack))
  echo "$target $scalar: code ${code[$scalar]} bytes (size - base image: $size_text - $base_text)," \
    "RAM ${ram[$scalar]} bytes (static $((size_ram - base_ram)) + stack $stack)"
done

# ---- 3. budgets ------------------------------------------------------------------------------------
status=0
(( 4 * instructions[q16_16] <= instructions[float] )) ||
  { echo "over budget: q16_16 ${instructions[q16_16]} > 1/4 of float ${instructions[float]}" >&2; status=1; }
(( code[q16_16] <= 4096 )) || { echo "over budget: ${code[q16_16]} > 4096 code bytes" >&2; status=1; }
(( ram[q16_16] <= 1024 )) || { echo "over budget: ${ram[q16_16]} > 1024 RAM bytes" >&2; status=1; }
echo "$target float: instructions=${instructions[float]} code=${code[float]} ram=${ram[float]} |" \
  "q16_16: instructions=${instructions[q16_16]} code=${code[q16_16]} ram=${ram[q16_16]}"
exit $status
