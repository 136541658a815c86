#!/usr/bin/env bash
# measure.sh [BUILD_DIR] — the control core on an emulated Cortex-M4F.
#
# Cross-compiles the portable control cycle (estimator + reference + TSK + pulse mapping,
# firmware/core/control_cycle.cpp with the default model, in libfwcore.a) for Cortex-M4F
# (hard float, -O2), then:
#   1. fails if the core, linked alone, contains heap, exception or double-precision symbols
#      (malloc/free/new/delete, __cxa_throw, __aeabi_d*, __aeabi_f2d ...), as tests/cross does;
#   2. runs the measurement image under qemu-system-arm -M mps2-an386 -icount shift=0 and reads
#      the instruction count per cycle (SysTick, calibrated against a loop of known length,
#      minus the same loop with an empty step) and the stack depth of a cycle;
#   3. takes the core's code (.core_text + .core_data initialisers) and static RAM (.core_data
#      + .core_bss) from the linker's dedicated sections; RAM = static + measured stack;
#   4. runs the pulse fingerprint image (qemu/pulse_hash_main.cpp): a hash of every law's pulses
#      over the same cycles, to compare bit for bit between two trees;
#   5. fails if a budget is exceeded: 2000 instructions per cycle (the TSK, with the chirp, the
#      adaptive TSK, the two-input TSK and the TSK of state-feedback laws), 32 KiB code, 8 KiB
#      RAM; the stack is the deepest of the measured laws'.
# The last line is   cycle_instructions=<n> code_bytes=<n> ram_bytes=<n>
# A missing toolchain or qemu-system-arm is a failure, not a skip: CI installs them.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
build=${1:-"$root/build/fw-qemu"}
mkdir -p "$build"
build=$(cd "$build" && pwd)

fail() {
  echo "measure FAILED: $*" >&2
  exit 1
}

for tool in arm-none-eabi-g++ arm-none-eabi-ar arm-none-eabi-nm arm-none-eabi-size qemu-system-arm; do
  command -v "$tool" >/dev/null 2>&1 ||
    fail "$tool not found; install gcc-arm-none-eabi libnewlib-arm-none-eabi" \
      "libstdc++-arm-none-eabi-newlib qemu-system-arm"
done

arch=(-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16)
cxxflags=("${arch[@]}" -O2 -std=c++17 -ffunction-sections -fdata-sections -fno-exceptions
  -fno-rtti -fno-threadsafe-statics -Wall -Wextra -Wpedantic -Werror -Wshadow -Wconversion
  -Wdouble-promotion -Wold-style-cast -Wcast-align -Wnon-virtual-dtor -Woverloaded-virtual
  -Wnull-dereference -Wimplicit-fallthrough
  -I"$root/firmware" -I"$root/control/include" -I"$root/src" -I"$here/qemu")

cd "$build"
rm -f ./*.o libfwcore.a
# ---- the core, as a library of its own (the linker script places its sections apart) ---------
arm-none-eabi-g++ "${cxxflags[@]}" -c "$here/core/control_cycle.cpp" -o control_cycle.o
arm-none-eabi-g++ "${cxxflags[@]}" -c "$here/qemu/core_instance.cpp" -o core_instance.o
arm-none-eabi-ar rcs libfwcore.a control_cycle.o core_instance.o
arm-none-eabi-g++ "${arch[@]}" -c "$here/qemu/startup.S" -o startup.o
arm-none-eabi-g++ "${cxxflags[@]}" -c "$here/qemu/core_only_main.cpp" -o core_only_main.o
arm-none-eabi-g++ "${cxxflags[@]}" -c "$here/qemu/measure_main.cpp" -o measure_main.o
arm-none-eabi-g++ "${cxxflags[@]}" -c "$here/qemu/pulse_hash_main.cpp" -o pulse_hash_main.o
arm-none-eabi-g++ "${cxxflags[@]}" -c "$here/core/params.cpp" -o params.o

ldflags=("${arch[@]}" -nostartfiles -T "$here/qemu/mps2_an386.ld" -Wl,--gc-sections)
arm-none-eabi-g++ "${ldflags[@]}" --specs=nano.specs --specs=nosys.specs \
  -Wl,-Map=core_only.map startup.o core_only_main.o libfwcore.a -o core_only.elf ||
  fail "linking the core-only image"
arm-none-eabi-g++ "${ldflags[@]}" --specs=nano.specs --specs=rdimon.specs \
  -Wl,-Map=measure.map startup.o measure_main.o libfwcore.a -o measure.elf ||
  fail "linking the measurement image"
arm-none-eabi-g++ "${ldflags[@]}" --specs=nano.specs --specs=rdimon.specs \
  startup.o pulse_hash_main.o params.o control_cycle.o -o pulse_hash.elf ||
  fail "linking the pulse fingerprint image"

# ---- 1. forbidden symbols in the core linked alone -------------------------------------------
forbidden='^(malloc|free|calloc|realloc|_malloc_r|_free_r|_calloc_r|_realloc_r|_sbrk|_sbrk_r'
forbidden+='|__cxa_throw|__cxa_allocate_exception|__gxx_personality_v0|__aeabi_f2d|__aeabi_d.*'
forbidden+='|_Znw.*|_Zna.*|_Zdl.*|_Zda.*)$'
found=$(arm-none-eabi-nm core_only.elf | awk '{ print $NF }' | grep -E "$forbidden" | sort -u || true)
if [[ -n "$found" ]]; then
  echo "forbidden symbols in core_only.elf (see $build/core_only.map):" >&2
  echo "$found" | sed 's/^/  /' >&2
  fail "heap, exception or double-precision code in the control core"
fi
echo "core symbols: no heap, exceptions or double-precision helpers (core_only.elf)"
defined=$(arm-none-eabi-nm --defined-only libfwcore.a | awk 'NF == 3 { print $3 }' | sort -u)
needed=$(arm-none-eabi-nm -u libfwcore.a | awk 'NF == 2 { print $2 }' | sort -u)
echo "core's references outside itself: $(comm -23 <(echo "$needed") <(echo "$defined") | tr '\n' ' ')"

# ---- 2. run under QEMU -----------------------------------------------------------------------
out=$(timeout 120 qemu-system-arm -M mps2-an386 -cpu cortex-m4 -nographic -monitor none \
  -semihosting-config enable=on,target=native -icount shift=0 -kernel measure.elf 2>&1) ||
  { echo "$out" >&2; fail "qemu-system-arm run failed (exit $?)"; }
echo "$out"
value() { sed -n "s/.*\b$1=\([0-9]*\).*/\1/p" <<<"$out" | head -n 1; }
known_instr=$(value known_loop_instructions)
known_ticks=$(value known_loop_ticks)
cycles=$(value cycles)
core_ticks=$(value core_ticks)
base_ticks=$(value base_ticks)
core_max=$(value core_max_ticks)
ident_ticks=$(value ident_ticks)
adaptive_ticks=$(value adaptive_ticks)
stack=$(value stack_bytes)
tsk2_ticks=$(value tsk2_ticks)
tsk2_stack=$(value tsk2_stack_bytes)
pdc_ticks=$(value pdc_ticks)
pdc_stack=$(value pdc_stack_bytes)
shaped_ticks=$(value shaped_ticks)
shaped_stack=$(value shaped_stack_bytes)
for v in known_instr known_ticks cycles core_ticks base_ticks core_max ident_ticks adaptive_ticks stack \
  tsk2_ticks tsk2_stack pdc_ticks pdc_stack shaped_ticks shaped_stack; do
  [[ -n "${!v}" ]] || fail "no $v in the QEMU output"
done
[[ "$known_ticks" -gt 0 ]] || fail "SysTick did not count"
# instructions = ticks * known_instr / known_ticks (about 40 per tick at 25 MHz)
cycle_instructions=$(( ( (core_ticks - base_ticks) * known_instr + known_ticks * cycles / 2 )
                      / (known_ticks * cycles) ))
max_instructions=$(( core_max * known_instr / known_ticks ))
echo "instructions per tick: $(( known_instr / known_ticks ))" \
  "(from a loop of $known_instr instructions)"
echo "control cycle: mean $cycle_instructions instructions over $cycles cycles," \
  "max about $max_instructions (SysTick resolution)"
ident_instructions=$(( ( (ident_ticks - base_ticks) * known_instr + known_ticks * cycles / 2 )
                      / (known_ticks * cycles) ))
echo "with the identification chirp: mean $ident_instructions instructions" \
  "($(( ident_instructions - cycle_instructions )) more)"
adaptive_instructions=$(( ( (adaptive_ticks - base_ticks) * known_instr + known_ticks * cycles / 2 )
                         / (known_ticks * cycles) ))
echo "with the adaptive TSK (ctrl 5): mean $adaptive_instructions instructions" \
  "($(( adaptive_instructions - cycle_instructions )) more)"
tsk2_instructions=$(( ( (tsk2_ticks - base_ticks) * known_instr + known_ticks * cycles / 2 )
                     / (known_ticks * cycles) ))
echo "with the two-input TSK (ctrl 4): mean $tsk2_instructions instructions, stack $tsk2_stack bytes"
(( tsk2_stack > stack )) && stack=$tsk2_stack  # RAM counts the deepest law
pdc_instructions=$(( ( (pdc_ticks - base_ticks) * known_instr + known_ticks * cycles / 2 )
                    / (known_ticks * cycles) ))
echo "with the TSK of state-feedback laws (ctrl 6): mean $pdc_instructions instructions," \
  "stack $pdc_stack bytes"
(( pdc_stack > stack )) && stack=$pdc_stack
shaped_instructions=$(( ( (shaped_ticks - base_ticks) * known_instr + known_ticks * cycles / 2 )
                       / (known_ticks * cycles) ))
echo "with the reference shaper shaping (ctrl 6): mean $shaped_instructions instructions" \
  "($(( shaped_instructions - pdc_instructions )) more), stack $shaped_stack bytes"
(( shaped_stack > stack )) && stack=$shaped_stack

# ---- 3. sizes --------------------------------------------------------------------------------
section() { arm-none-eabi-size -A measure.elf | awk -v s="$1" '$1 == s { print $2 }'; }
core_text=$(section .core_text)
core_data=$(section .core_data)
core_bss=$(section .core_bss)
for v in core_text core_data core_bss; do [[ -n "${!v}" ]] || fail "no section for $v"; done
code_bytes=$((core_text + core_data))
ram_bytes=$((core_data + core_bss + stack))
echo "core sections: .core_text=$core_text .core_data=$core_data .core_bss=$core_bss;" \
  "stack of one cycle=$stack"
echo "(core = libfwcore.a + the libm functions it calls; compiled -O2 for Cortex-M4F hard float)"

# ---- 4. the pulses' fingerprint ------------------------------------------------------------
hashes=$(timeout 120 qemu-system-arm -M mps2-an386 -cpu cortex-m4 -nographic -monitor none \
  -semihosting-config enable=on,target=native -icount shift=0 -kernel pulse_hash.elf 2>&1) ||
  { echo "$hashes" >&2; fail "the pulse fingerprint image failed"; }
[[ $(grep -c '^pulse_hash ' <<<"$hashes") -eq 9 ]] || { echo "$hashes" >&2; fail "no pulse hashes"; }
echo "$hashes"

# ---- 5. budgets ------------------------------------------------------------------------------
status=0
(( cycle_instructions <= 2000 )) || { echo "over budget: $cycle_instructions > 2000 instructions" >&2; status=1; }
(( ident_instructions <= 2000 )) || { echo "over budget: $ident_instructions > 2000 instructions with the chirp" >&2; status=1; }
(( adaptive_instructions <= 2000 )) || { echo "over budget: $adaptive_instructions > 2000 instructions with the adaptive TSK" >&2; status=1; }
(( tsk2_instructions <= 2000 )) || { echo "over budget: $tsk2_instructions > 2000 instructions with the two-input TSK" >&2; status=1; }
(( pdc_instructions <= 2000 )) || { echo "over budget: $pdc_instructions > 2000 instructions with the TSK of state-feedback laws" >&2; status=1; }
(( shaped_instructions <= 2000 )) || { echo "over budget: $shaped_instructions > 2000 instructions with the reference shaper" >&2; status=1; }
(( code_bytes <= 32768 )) || { echo "over budget: $code_bytes > 32768 code bytes" >&2; status=1; }
(( ram_bytes <= 8192 )) || { echo "over budget: $ram_bytes > 8192 RAM bytes" >&2; status=1; }
echo "cycle_instructions=$cycle_instructions code_bytes=$code_bytes ram_bytes=$ram_bytes"
exit $status
