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

# One clang build under AddressSanitizer + UndefinedBehaviorSanitizer for the unit tests (again)
# and the libFuzzer targets' short runs of the file readers. The preset builds only what it runs:
# the unit tests' executables (target unit_tests) and the fuzz targets; the header they compile
# from `fis codegen` comes from the ci stage's program, which therefore is not built a second time.
cmake --preset asan -DBICOPTER_CODEGEN_PROGRAM="$PWD/build/ci/apps/bicopter/bicopter"
cmake --build --preset asan -j "$jobs"
ctest --preset fuzz -j "$jobs"
ctest --preset asan -j "$jobs"
