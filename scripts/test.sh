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

# Short libFuzzer runs of the file readers (clang, sanitizers on).
stage fuzz-build configure_and_build fuzz
stage fuzz-test ctest --preset fuzz -j "$jobs"

# The unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer: the preset builds
# only their executables (target unit_tests); the header they compile from `fis codegen` comes
# from the ci stage's program, which therefore is not built a second time.
stage asan-build configure_and_build asan \
  -DBICOPTER_CODEGEN_PROGRAM="$PWD/build/ci/apps/bicopter/bicopter"
stage asan-test ctest --preset asan -j "$jobs" -L unit
