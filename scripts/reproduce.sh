#!/usr/bin/env bash
# The main job: sets up everything, builds the bicopter program and runs every experiment of
# the paper in simulation (10-degree step, five tracking cases, three robustness runs, three
# Monte Carlo batches), writing each run's trace, metrics and plots under OUT (default out/)
# and a summary table to OUT/summary.md.
#
# These are simulations on a reconstructed plant, with the simulator's initial hand-designed
# TSK controller (models/initial_tsk.toml), not measurements on hardware.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}

scripts/install-deps.sh
cmake --preset ci >/dev/null
cmake --build --preset ci --target bicopter -j "$(nproc)"
bicopter=build/ci/apps/bicopter/bicopter

scenarios=(step_10 track_10 track_12 track_15 track_17 track_20
  robust_rotor1_high robust_rotor2_high robust_alternating mc_track_10 mc_track_20 mc_step_10)

mkdir -p "$out"
summary="$out/summary.md.tmp"
{
  echo "# Paper experiments in simulation"
  echo
  echo "Simulated on a reconstructed plant (not hardware) with models/initial_tsk.toml."
  echo "True bar angle, with the estimate (what an IMU-based rig sees) in brackets."
  echo "Monte Carlo rows (mc_*) are mean ± standard deviation over their trials."
  echo
  echo "| scenario | RMSE deg | IAE deg*s | max abs error deg | steady-state error deg | overshoot % |"
  echo "| --- | --- | --- | --- | --- | --- |"
} >"$summary"

for s in "${scenarios[@]}"; do
  rm -rf "${out:?}/$s"
  "$bicopter" run "scenarios/$s.toml" --out "$out/$s" --quiet
  # Batches hold means at the top level and standard deviations under "std" / "estimate_std".
  jq -r --arg s "$s" '
    def r: if . == null then "n/a" else (. * 1000 | round / 1000 | tostring) end;
    def v(k): (.[k] | r) + (if .std then " ± " + (.std[k] | r) else "" end)
      + " (" + (.estimate[k] | r) + (if .estimate_std then " ± " + (.estimate_std[k] | r) else "" end) + ")";
    "| \($s) | \(v("rmse_deg")) | \(v("iae_deg_s")) | \(v("max_abs_error_deg"))"
    + " | \(v("steady_state_error_deg")) | \(v("overshoot_pct")) |"' "$out/$s/metrics.json" >>"$summary"
done
mv "$summary" "$out/summary.md"
cat "$out/summary.md"
echo
echo "reproduce: traces, metrics and plots under $out/<scenario>/"
