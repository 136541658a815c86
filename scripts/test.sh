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

ci_build() {
  cmake --preset ci
  cmake --build --preset ci -j "$jobs"
}

# One clang build with AddressSanitizer + UndefinedBehaviorSanitizer at -O1 (sanitize preset)
# runs the unit tests again and, for 15 s each, the libFuzzer targets of the file readers: the
# preset builds only their executables (targets unit_tests and fuzz_targets). The header the
# unit tests compile from `fis codegen` comes from the ci stage's program, which therefore is
# not built a second time.
sanitize_build() {
  cmake --preset sanitize -DBICOPTER_CODEGEN_PROGRAM="$PWD/build/ci/apps/bicopter/bicopter"
  cmake --build --preset sanitize -j "$jobs"
}

stage install-deps scripts/install-deps.sh
stage format scripts/check-format.sh
stage ci-build ci_build
stage ci-test ctest --preset ci -j "$jobs"
stage sanitize-build sanitize_build
stage sanitize-test ctest --preset sanitize -j "$jobs"
