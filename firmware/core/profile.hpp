// core/profile.hpp — what a firmware build flies from power-up: a controller profile as data.
//
// The one-input TSK model (the TSK and adaptive TSK laws share it), the two-input TSK model,
// and the parameter values that select the law and set its settings, by their names in the
// parameter table (core/params.cpp). begin() sets each value through set_param(), so a profile
// gets the same range checks as a `set` command. `bicopter firmware PROFILE.toml --out DIR`
// writes one from a simulator profile (core/default_model.hpp picks it up); the default build's
// is the paper's model with every parameter at its default.
#ifndef FW_CORE_PROFILE_HPP
#define FW_CORE_PROFILE_HPP

#include <cstddef>

#include "control/tsk2_law.hpp"
#include "core/tsk_model.hpp"

namespace fw {

struct ParamSetting {
  const char* name;  // a name of the parameter table, e.g. "ctrl", "ad_gain"
  float value;
};

struct FirmwareProfile {
  const TskModel* tsk;                    // the one-input TSK
  const control::Tsk2Model<float>* tsk2;  // the two-input TSK
  const ParamSetting* params;             // set at power-up, in order (nullptr: none)
  std::size_t param_count;
};

}  // namespace fw

#endif  // FW_CORE_PROFILE_HPP
