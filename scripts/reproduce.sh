#!/usr/bin/env bash
# The main job: sets up everything, builds the bicopter program and runs every experiment of
# the paper in simulation with `bicopter reproduce` (10-degree step, five tracking cases, three
# robustness runs, three Monte Carlo batches, and the comparison of every controller profile),
# writing OUT/report.md, OUT/report.html, OUT/summary.json and one run directory per experiment
# (default OUT = out/). docs/reproduce.md explains what is run and how to read the report.
#
# These are simulations on a reconstructed plant, not measurements on hardware.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}

scripts/install-deps.sh
cmake --preset ci >/dev/null
cmake --build --preset ci --target bicopter -j "$(nproc)"
build/ci/apps/bicopter/bicopter reproduce --out "$out"
