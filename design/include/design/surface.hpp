// design/surface.hpp — the control-curve method in two dimensions: a control surface over the
// error e [deg] and its rate ė [deg/s], and the two-input TSK (control/tsk2_law.hpp) realising it.
//
// The designer draws, per rotor, the duty curve along e (as in the one-input method) and the
// duty added along ė (a damping curve that may flatten where a noisy rate should stop pushing);
// the surface is their sum, u_j(e, ė) = curve_j(e) + rate_curve_j(ė). The model has one rule per
// pair of an e term and an ė term, "IF e is E_i AND ė is D_k THEN u_j = b + a_e·e + a_d·ė +
// a_i·∫e", product conjunction. Its realised surface
//   u_j(e, ė) = Σ μ_i(e)·μ_k(ė)·(b_ik + a_e,ik·e + a_d,ik·ė) / Σ μ_i(e)·μ_k(ė)
// is linear in the consequents, so the two fits of the one-input method carry over:
//   local          rule (i, k)'s plane passes through the surface at the two terms' cores with
//                  the curves' mean slopes over the terms' supports;
//   least_squares  all planes at once, minimising the RMS gap over the product of the e grid
//                  (grid_step_deg) and the ė grid (grid_step_deg_s), with the fitting layer's
//                  ridge of 1e-10 towards the local solution as in one dimension.
// The integral coefficient is common to every rule, as in the one-input method.
#ifndef DESIGN_SURFACE_HPP
#define DESIGN_SURFACE_HPP

#include <cstddef>
#include <string>
#include <vector>

#include "bicopter/interop/model.hpp"
#include "design/design.hpp"

namespace design {

struct SurfaceRule {
  std::size_t error_term = 0, rate_term = 0;
  /// [rotor][0] offset %, [1] % per deg, [2] % per deg/s, [3] % per deg·s
  double consequent[2][4] = {};
};

struct SurfaceModel {
  sim::TskModel header;  ///< name, ranges, signals, fallback; its rules' terms are the e terms
  std::vector<sim::TskRule> rate_terms;
  double rate_min_deg_s = -100.0, rate_max_deg_s = 100.0;
  std::vector<SurfaceRule> rules;  ///< error term major: rule i·(rate terms) + k
};

/// The gap between the realised and the designed surface on the design grid [duty-%].
struct SurfaceGap {
  double rms_pct = 0.0;
  double max_pct = 0.0;
  double max_at_deg = 0.0, max_at_deg_s = 0.0;
};

struct SurfaceResult {
  SurfaceModel model;  ///< with the chosen fit's consequents
  SurfaceModel local_model, least_squares_model;
  SurfaceGap gap[2], local_gap[2], least_squares_gap[2];
};

/// The designed surface of `rotor` at (e, ė).
double designed_surface(const Design& d, int rotor, double e_deg, double rate_deg_s) noexcept;
/// u_rotor(e, ė) of a model's surface (∫e at 0).
double realised(const SurfaceModel& m, int rotor, double e_deg, double rate_deg_s) noexcept;

/// Both fits of a two-input design (d.two_input()); throws bicopter::InputError when a
/// partition leaves part of its range uncovered.
SurfaceResult run_surface_design(const Design& d);

/// The model as the one desktop model type, for FLL/FIS and the simulator's tsk2 controller:
/// inputs e, de (ranges locked: the controller clamps both), ie; outputs rotor1, rotor2; one
/// Linear term per rule, coefficients [a_e, a_d, a_i, offset]; conjunction AlgebraicProduct.
bicopter::interop::Model to_fuzzy_model(const SurfaceModel& m);

/// The inverse of to_fuzzy_model: a two-input model in its layout (a tsk2 controller's model,
/// e.g. models/tsk2.fll) as a SurfaceModel, for firmware_header(). Throws bicopter::InputError
/// (naming `file`) when the model has another layout.
SurfaceModel surface_model(const bicopter::interop::Model& m, const std::string& file);

/// The model as firmware data: a header defining `inline constexpr control::Tsk2Model<float>
/// <symbol>` with float literals (core/models/tsk2_model.hpp), its first comment lines
/// `provenance`. Throws bicopter::InputError (naming `file`) when the model does not fit the
/// firmware's capacities.
std::string firmware_header(const SurfaceModel& m, const std::string& symbol,
                            const std::string& guard, const std::string& provenance,
                            const std::string& file);

}  // namespace design

#endif  // DESIGN_SURFACE_HPP
