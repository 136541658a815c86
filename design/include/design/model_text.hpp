// design/model_text.hpp — a designed model as the model file `bicopter design` writes (and
// `bicopter reproduce` writes for each bench): a header naming what generated it and the
// realised curves' gaps, then the model (sim::write_tsk_model).
#ifndef DESIGN_MODEL_TEXT_HPP
#define DESIGN_MODEL_TEXT_HPP

#include <string>

#include "design/design.hpp"

namespace design {

/// "local          RMS gap 0.1 %, max 0.3 % at e = 1.5 deg".
std::string gap_line(const char* fit, const CurveGap& g);

/// The model file of a one-input design; `generated_by` (one line) names the command or run
/// that designed it, e.g. "`bicopter design models/paper_tsk.design.toml`".
std::string model_text(const Design& d, const DesignResult& r, const std::string& generated_by);

}  // namespace design

#endif  // DESIGN_MODEL_TEXT_HPP
