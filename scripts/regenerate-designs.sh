#!/bin/sh
# Regenerates every file `bicopter design` wrote into the tree (the shipped models, the two-input
# profile and the firmware's model headers), each with the command its header names.
# Usage: scripts/regenerate-designs.sh [BICOPTER]   (default build/ci/apps/bicopter/bicopter)
set -eu
cd "$(dirname "$0")/.."
b=${1:-build/ci/apps/bicopter/bicopter}
"$b" design models/paper_e_only.design.toml --out models/paper_e_only.toml
"$b" design models/paper_tsk.design.toml --out models/paper_tsk.toml \
  --firmware-header firmware/core/models/paper_tsk_model.hpp
"$b" design models/paper_tsk.design.toml --out models/paper_tsk.toml \
  --firmware-header firmware/core/models/paper_tsk_q16_model.hpp --scalar q16_16
"$b" design models/tsk2.design.toml --out models/tsk2.fll --profile controllers/tsk2.toml \
  --firmware-header firmware/core/models/tsk2_model.hpp
# The two-input header is written without clang-format guards; format it as CI checks.
clang-format -i firmware/core/models/tsk2_model.hpp
