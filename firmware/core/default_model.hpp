// core/default_model.hpp — the controller profile the firmware flies by default.
//
// By default the project's design of the paper's controller (models/paper_tsk.design.toml →
// models/paper_tsk.toml, generated as firmware data by `bicopter design --firmware-header`; the
// model `bicopter reproduce` flies in simulation) with every parameter at its default. A build
// for another profile defines BICOPTER_FIRMWARE_PROFILE and puts the directory written by
// `bicopter firmware PROFILE.toml --out DIR` on the include path (CMake:
// -DBICOPTER_FIRMWARE_PROFILE_DIR=DIR; PlatformIO: docs/firmware.md), whose
// firmware_profile.hpp defines the same two names. kDefaultEngines are the profile's engines,
// built by the compiler.
#ifndef FW_CORE_DEFAULT_MODEL_HPP
#define FW_CORE_DEFAULT_MODEL_HPP

#ifdef BICOPTER_FIRMWARE_PROFILE
#include "firmware_profile.hpp"
#else
#include "core/profile.hpp"
#include "models/paper_tsk_model.hpp"
#include "models/tsk2_model.hpp"

namespace fw {

inline constexpr const TskModel& kDefaultModel = kPaperTskModel;
inline constexpr FirmwareProfile kDefaultProfile = {&kPaperTskModel, &kTsk2Model, nullptr, 0};

}  // namespace fw
#endif

namespace fw {

/// The default profile's engines, built by the compiler (core/profile.hpp).
inline constexpr ProfileEngines kDefaultEngines = build_engines(kDefaultProfile);

}  // namespace fw

#endif  // FW_CORE_DEFAULT_MODEL_HPP
