#!/usr/bin/env bash
# Sets up everything and runs the whole test suite: the README's test command, run by CI.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
scripts/check-format.sh

jobs=$(nproc)
cmake --preset ci
cmake --build --preset ci -j "$jobs"
ctest --preset ci -j "$jobs"

# Short libFuzzer runs of the file readers (clang, sanitizers on).
cmake --preset fuzz
cmake --build --preset fuzz -j "$jobs"
ctest --preset fuzz -j "$jobs"

# The unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer: the preset builds
# only their executables (target unit_tests); the header they compile from `fis codegen` comes
# from the ci stage's program, which therefore is not built a second time.
cmake --preset asan -DBICOPTER_CODEGEN_PROGRAM="$PWD/build/ci/apps/bicopter/bicopter"
cmake --build --preset asan -j "$jobs"
ctest --preset asan -j "$jobs" -L unit
