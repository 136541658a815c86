// core/models/pdc_tsk_model.hpp — the TSK of state-feedback laws of
// controllers/pdc_tsk.toml as the simulator designs it on the reference bench, in float:
// the observer (its model Φ, Γ and gain L; the gains K are the rules'), the reference
// feedforward and each rule's premise term and gains over [θ, θ', u_f, z]. Checked
// against the profile by tests/firmware/test_pdc_model_header.cpp. Do not edit.
#ifndef FW_CORE_MODELS_PDC_TSK_MODEL_HPP
#define FW_CORE_MODELS_PDC_TSK_MODEL_HPP

#include "control/pdc_law.hpp"

namespace fw {

inline constexpr control::StateFeedbackParams<float> kPdcTskObserver = {
    {3,
     {{0.999206172f, 0.0197676859f, 0.00191392012f},
      {-0.0790707436f, 0.976594264f, 0.182471632f},
      {0.0f, 0.0f, 0.765928338f}},
     {0.000174194886f, 0.0255189349f, 0.234071662f},
     {0.0426801313f, 1.26435655f, -1.14248282f},
     {}},
    300.0f,
    30.0f,
    {50.0f, 50.0f},
    true,
    1.0f,
    {0.0f, 0.0f, 0.0f},
    {0.0f, 0.0f, 0.0f}};

inline constexpr control::PdcRules<float> kPdcTskRules = {
    3,
    4,
    {{tsk::Shape::Trapezoid, -tsk::infinity<float>(), -tsk::infinity<float>(), -3.38196608f,
      -2.02679429f, 1.0f},
     {tsk::Shape::Trapezoid, -3.38196608f, -2.02679429f, 2.02679429f, 3.38196608f, 1.0f},
     {tsk::Shape::Trapezoid, 2.02679429f, 3.38196608f, tsk::infinity<float>(),
      tsk::infinity<float>(), 1.0f}},
    {{63.0200655f, 9.23005954f, 4.08847044f, 55.0869666f},
     {101.807731f, 9.16331487f, 1.99267739f, 92.8067562f},
     {63.0200655f, 9.23005954f, 4.08847044f, 55.0869666f}},
    1};

}  // namespace fw

#endif  // FW_CORE_MODELS_PDC_TSK_MODEL_HPP
