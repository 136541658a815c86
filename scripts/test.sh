#!/usr/bin/env bash
# Sets up everything and runs the whole test suite: the README's test command, run by CI.
# Each stage prints its wall and CPU time (user + sys, its child processes included).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

stage() {
  local TIMEFORMAT="test.sh: stage $1: %R s wall, %U s user, %S s sys"
  shift
  time "$@"
}

configure_and_build() {
  local preset=$1
  shift
  cmake --preset "$preset" "$@"
  cmake --build --preset "$preset" -j "$jobs"
}

stage install-deps scripts/install-deps.sh
stage format scripts/check-format.sh

stage ci-build configure_and_build ci
stage ci-test ctest --preset ci -j "$jobs"

# One clang build with AddressSanitizer + UndefinedBehaviorSanitizer (sanitize preset) runs the
# unit tests again and, for 15 s each, the libFuzzer targets of the file readers: the preset
# builds only their executables (targets unit_tests and fuzz_targets). The header the unit tests
# compile from `fis codegen` comes from the ci stage's program, which therefore is not built a
# second time.
stage sanitize-build configure_and_build sanitize \
  -DBICOPTER_CODEGEN_PROGRAM="$PWD/build/ci/apps/bicopter/bicopter"
stage sanitize-test ctest --preset sanitize -j "$jobs"
