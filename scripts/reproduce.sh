#!/usr/bin/env bash
# The main job: sets up everything, builds the bicopter program and runs every experiment of
# the paper in simulation with `bicopter reproduce` (10-degree step, five tracking cases, the
# robustness runs in both readings, three Monte Carlo batches) under the paper's controller and
# the project's improved TSK on every bench in benches/, writing OUT/report.md, OUT/report.html,
# OUT/summary.json and one run directory per bench, controller and experiment (default
# OUT = out/); then `bicopter compare`, every controller profile on the same experiments, into
# OUT/compare/, and on paper_rig (each profile with its tuning for that bench,
# controllers/paper_rig/<name>.toml, where one ships) into OUT/compare_paper_rig/. docs/reproduce.md explains what is run and how to read the reports.
#
# These are simulations on a reconstructed plant, not measurements on hardware.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}

scripts/install-deps.sh
cmake --preset ci >/dev/null
cmake --build --preset ci --target bicopter -j "$(nproc)"
build/ci/apps/bicopter/bicopter reproduce --out "$out"
build/ci/apps/bicopter/bicopter compare --out "$out/compare"
build/ci/apps/bicopter/bicopter compare --bench benches/paper_rig.toml --out "$out/compare_paper_rig"
