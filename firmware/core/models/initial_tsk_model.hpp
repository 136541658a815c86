// core/models/initial_tsk_model.hpp — models/initial_tsk.toml as firmware data.
//
// The project's shipped initial hand design (a gain-scheduled PID-like surface on e with rate
// and integral terms; NOT the paper's design — see the TOML's header for its derivation),
// transcribed by hand until the codegen tool emits this file. tests/firmware checks every
// number against the TOML through the simulator's loader, and the two controllers' outputs
// against each other, so the copies cannot drift apart silently.
#ifndef FW_CORE_MODELS_INITIAL_TSK_MODEL_HPP
#define FW_CORE_MODELS_INITIAL_TSK_MODEL_HPP

#include "../tsk_model.hpp"

namespace fw {

namespace initial_tsk {
// Rotor 1 pushes θ up, rotor 2 down; rotor 2's gains are mirrored and 5 % larger.
constexpr float kRate1 = 5.0f, kIntegral1 = 7.5f, kRate2 = -5.25f, kIntegral2 = -7.875f;
constexpr TskRuleConsequent r1(float offset, float error) {
  return {offset, error, kRate1, kIntegral1};
}
constexpr TskRuleConsequent r2(float offset, float error) {
  return {offset, error, kRate2, kIntegral2};
}
}  // namespace initial_tsk

inline constexpr TskModel kInitialTskModel = {
    30.0f,
    {-10.0f, -6.0f, -3.0f, -1.5f, -1.0f, -0.5f, -0.25f, 0.0f, 0.25f, 0.5f, 1.0f, 1.5f, 3.0f, 6.0f,
     10.0f},
    {
        {initial_tsk::r1(-10.0f, 9.0f), initial_tsk::r2(113.0f, -9.45f)},  // VLN
        {initial_tsk::r1(14.0f, 9.0f), initial_tsk::r2(87.8f, -9.45f)},    // LN
        {initial_tsk::r1(41.0f, 12.0f), initial_tsk::r2(59.45f, -12.6f)},  // MLN
        {initial_tsk::r1(50.0f, 15.0f), initial_tsk::r2(50.0f, -15.75f)},  // MN
        {initial_tsk::r1(50.0f, 15.0f), initial_tsk::r2(50.0f, -15.75f)},  // MSN
        {initial_tsk::r1(50.0f, 15.0f), initial_tsk::r2(50.0f, -15.75f)},  // SN
        {initial_tsk::r1(50.0f, 15.0f), initial_tsk::r2(50.0f, -15.75f)},  // VSN
        {initial_tsk::r1(50.0f, 15.0f), initial_tsk::r2(50.0f, -15.75f)},  // Z
        {initial_tsk::r1(50.0f, 15.0f), initial_tsk::r2(50.0f, -15.75f)},  // VSP
        {initial_tsk::r1(50.0f, 15.0f), initial_tsk::r2(50.0f, -15.75f)},  // SP
        {initial_tsk::r1(50.0f, 15.0f), initial_tsk::r2(50.0f, -15.75f)},  // MSP
        {initial_tsk::r1(50.0f, 15.0f), initial_tsk::r2(50.0f, -15.75f)},  // MP
        {initial_tsk::r1(59.0f, 12.0f), initial_tsk::r2(40.55f, -12.6f)},  // MLP
        {initial_tsk::r1(86.0f, 9.0f), initial_tsk::r2(12.2f, -9.45f)},    // LP
        {initial_tsk::r1(110.0f, 9.0f), initial_tsk::r2(-13.0f, -9.45f)},  // VLP
    },
    {50.0f, 50.0f},
    0.0f,
    20.0f,
    1e9f,
};

}  // namespace fw

#endif  // FW_CORE_MODELS_INITIAL_TSK_MODEL_HPP
