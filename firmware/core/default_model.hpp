// core/default_model.hpp — the TSK model the firmware flies by default.
//
// The project's design of the paper's controller (models/paper_tsk.design.toml → models/
// paper_tsk.toml), generated as firmware data by `bicopter design --firmware-header`; the same
// model `bicopter reproduce` flies in simulation.
#ifndef FW_CORE_DEFAULT_MODEL_HPP
#define FW_CORE_DEFAULT_MODEL_HPP

#include "models/paper_tsk_model.hpp"

namespace fw {

inline constexpr const TskModel& kDefaultModel = kPaperTskModel;

}  // namespace fw

#endif  // FW_CORE_DEFAULT_MODEL_HPP
