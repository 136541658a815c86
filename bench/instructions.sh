#!/usr/bin/env bash
# Instructions per evaluation (both outputs) of the paper-shaped controller, tsk vs fuzzylite,
# counted by valgrind's callgrind; deterministic, unlike wall-clock timings.
#
# Method. instructions_driver (bench/instructions_driver.cpp) builds the engine, then calls a
# noinline extern "C" function instr_eval_<engine>(x, out) N times on the precomputed inputs.
#  * --toggle-collect=instr_eval_<engine> makes callgrind count only inside that function (and
#    what it calls): engine construction, the input table and the driver loop are not counted.
#  * The driver runs twice, N1 and N2 evaluations, and the result is
#    (Ir(N2) - Ir(N1)) / (N2 - N1): anything paid once inside the collected region (first-call
#    PLT resolution into libfuzzylite, cold paths) cancels as well.
# What is left is the cost of one call: evaluation plus the call/return of the wrapper (a few
# instructions, as in any caller that does not inline).
#
# Usage: bench/instructions.sh            (builds build/bench with `cmake --preset bench`)
#        ANNOTATE=1 bench/instructions.sh (also prints callgrind_annotate of the tsk run)
# Last line: instructions_per_eval tsk=<n> fuzzylite=<m>
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

for tool in cmake valgrind; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "instructions.sh: $tool is required but not installed" >&2
    exit 1
  fi
done

n1=${N1:-1000}
n2=${N2:-11000}

cmake --preset bench >/dev/null
cmake --build build/bench --target instructions_driver
driver="$root/build/bench/bench/instructions_driver"
if [[ ! -x "$driver" ]]; then
  echo "instructions.sh: $driver was not built (is fuzzylite or Google Benchmark missing?)" >&2
  exit 1
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Ir collected by one callgrind run: instructions_of ENGINE N
instructions_of() {
  local engine=$1 n=$2 out="$work/callgrind.$1.$2"
  valgrind --tool=callgrind --toggle-collect="instr_eval_${engine}" \
    --callgrind-out-file="$out" "$driver" "$engine" "$n" >/dev/null 2>"$work/valgrind.log" || {
    cat "$work/valgrind.log" >&2
    return 1
  }
  # "summary:" (older valgrind) or "totals:" holds the collected event counts, Ir first.
  awk '/^(summary|totals):/ { print $2; exit }' "$out"
}

per_eval() {
  local engine=$1 ir1 ir2
  ir1=$(instructions_of "$engine" "$n1")
  ir2=$(instructions_of "$engine" "$n2")
  echo "$engine: Ir($n1)=$ir1 Ir($n2)=$ir2" \
    "per eval=$(awk -v a="$ir1" -v b="$ir2" -v n="$((n2 - n1))" 'BEGIN { printf "%.2f", (b - a) / n }')" >&2
  # Rounded to the nearest integer.
  echo $(((ir2 - ir1 + (n2 - n1) / 2) / (n2 - n1)))
}

tsk=$(per_eval tsk)
fuzzylite=$(per_eval fuzzylite)

if [[ "${ANNOTATE:-0}" != 0 ]]; then
  callgrind_annotate --auto=yes --inclusive=no "$work/callgrind.tsk.$n2" >&2 || true
fi

echo "instructions_per_eval tsk=$tsk fuzzylite=$fuzzylite"
