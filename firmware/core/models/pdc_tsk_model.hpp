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
     {-0.0227623226f, 1.43983276f, -1.56365702f},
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
    {{tsk::Shape::Trapezoid, -tsk::infinity<float>(), -tsk::infinity<float>(), -4.6221565f,
      -4.1221565f, 1.0f},
     {tsk::Shape::Trapezoid, -4.6221565f, -4.1221565f, 4.1221565f, 4.6221565f, 1.0f},
     {tsk::Shape::Trapezoid, 4.1221565f, 4.6221565f, tsk::infinity<float>(), tsk::infinity<float>(),
      1.0f}},
    {{41.5989915f, 7.23152513f, 3.6525705f, 35.6842414f},
     {154.744693f, 14.7521267f, 3.44069126f, 140.183186f},
     {41.5989915f, 7.23152513f, 3.6525705f, 35.6842414f}},
    1};

}  // namespace fw

#endif  // FW_CORE_MODELS_PDC_TSK_MODEL_HPP
