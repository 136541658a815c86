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

/// A profile's engines, built from its models with their build statuses. For the profile a
/// build flies, the compiler builds them (kDefaultEngines, core/default_model.hpp): the
/// target's image then holds the built engines but not the builders and their validation. A
/// profile given at run time (the host's software in the loop) is built by the same functions
/// at run time.
struct ProfileEngines {
  TskEngine tsk{};
  tsk::Status tsk_status = tsk::Status::NotValidated;
  control::Tsk2Engine<float> tsk2{};
  tsk::Status tsk2_status = tsk::Status::NotValidated;
};

constexpr ProfileEngines build_engines(const FirmwareProfile& p) noexcept {
  ProfileEngines e{};
  e.tsk_status = build_engine(*p.tsk, e.tsk);
  e.tsk2_status = control::compile_tsk2(*p.tsk2, e.tsk2);
  return e;
}

}  // namespace fw

#endif  // FW_CORE_PROFILE_HPP
