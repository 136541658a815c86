// firmware/core/models/pdc_tsk_model.hpp holds the design of controllers/pdc_tsk.toml (the
// observer and every rule's gains, in float) for the firmware's QEMU measurement; this test
// designs the profile again and fails when a constant of the header is not the design's, cast
// to float. On a mismatch it writes the header it expects next to the test binary, to be
// copied over (and clang-formatted) when the change of design is intended.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "bicopter/interop/codegen.hpp"
#include "core/models/pdc_tsk_model.hpp"
#include "sim/pdc_controller.hpp"
#include "sim/scenario.hpp"
#include "sim/shaped_controller.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kRoot = BICOPTER_SOURCE_DIR;

std::string literal(double x) {
  if (std::isinf(x)) return x > 0 ? "tsk::infinity<float>()" : "-tsk::infinity<float>()";
  return bicopter::interop::float_literal(x);
}

template <std::size_t N>
std::string list(const double (&v)[N], std::size_t n) {
  std::string s = "{";
  for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + literal(v[i]);
  return s + "}";
}

std::string header(const sim::PdcController& c) {
  const control::StateFeedbackParams<double>& p = c.law_params();
  const control::PdcRules<double>& r = c.design().rules;
  const auto n = static_cast<std::size_t>(p.gains.states);
  std::ostringstream h;
  h << "// core/models/pdc_tsk_model.hpp — the TSK of state-feedback laws of\n"
       "// controllers/pdc_tsk.toml as the simulator designs it on the reference bench, in float:\n"
       "// the observer (its model Φ, Γ and gain L; the gains K are the rules'), the reference\n"
       "// feedforward and each rule's premise term and gains over [θ, θ', u_f, z]. Checked\n"
       "// against the profile by tests/firmware/test_pdc_model_header.cpp. Do not edit.\n"
       "#ifndef FW_CORE_MODELS_PDC_TSK_MODEL_HPP\n#define FW_CORE_MODELS_PDC_TSK_MODEL_HPP\n\n"
       "#include \"control/pdc_law.hpp\"\n\nnamespace fw {\n\n"
       "inline constexpr control::StateFeedbackParams<float> kPdcTskObserver = {\n"
    << "    {" << n << ",\n     {";
  for (std::size_t i = 0; i < n; ++i) h << (i ? ",\n      " : "") << list(p.gains.phi[i], n);
  h << "},\n     " << list(p.gains.gamma, n) << ",\n     " << list(p.gains.l, n) << ",\n     {}},\n"
    << "    " << literal(p.limit_us) << ",\n    " << literal(p.integral_limit_deg_s) << ",\n    "
    << list(p.base_duty_pct, 2) << ",\n    " << (p.reference_rate_feedforward ? "true" : "false")
    << ",\n    " << literal(p.reference_weight) << ",\n    " << list(p.feedforward_us, 3)
    << ",\n    " << list(p.lag_reference_us, 3) << "};\n\n"
    << "inline constexpr control::PdcRules<float> kPdcTskRules = {\n    " << r.terms << ",\n    "
    << r.gains << ",\n    {";
  for (std::size_t i = 0; i < r.terms; ++i) {
    const tsk::Term<double>& t = r.term[i];
    h << (i ? ",\n     " : "") << "{tsk::Shape::" << tsk::to_string(t.shape) << ", " << literal(t.a)
      << ", " << literal(t.b) << ", " << literal(t.c) << ", " << literal(t.d) << ", "
      << literal(t.height) << "}";
  }
  h << "},\n    {";
  for (std::size_t i = 0; i < r.terms; ++i) h << (i ? ",\n     " : "") << list(r.gain[i], r.gains);
  h << "},\n    " << r.fallback_rule << "};\n\n}  // namespace fw\n\n"
    << "#endif  // FW_CORE_MODELS_PDC_TSK_MODEL_HPP\n";
  return h.str();
}

TEST(PdcModelHeader, SaysWhatTheProfileDesigns) {
  const sim::Scenario s = sim::load_scenario((kRoot / "scenarios" / "track_10.toml").string(), {},
                                             {(kRoot / "controllers" / "pdc_tsk.toml").string()});
  const auto controller = sim::make_controller(s);
  const auto& pdc = dynamic_cast<const sim::PdcController&>(sim::unshaped(*controller));
  const control::StateFeedbackParams<double>& p = pdc.law_params();
  const control::StateFeedbackParams<float>& q = fw::kPdcTskObserver;
  const control::PdcRules<double>& r = pdc.design().rules;
  const control::PdcRules<float>& h = fw::kPdcTskRules;
  const auto f = [](double x) { return static_cast<float>(x); };
  bool same = q.gains.states == p.gains.states && h.terms == r.terms && h.gains == r.gains &&
              h.fallback_rule == r.fallback_rule && q.limit_us == f(p.limit_us) &&
              q.integral_limit_deg_s == f(p.integral_limit_deg_s) &&
              q.reference_rate_feedforward == p.reference_rate_feedforward &&
              q.reference_weight == f(p.reference_weight);
  for (int j = 0; j < 2; ++j) same = same && q.base_duty_pct[j] == f(p.base_duty_pct[j]);
  for (int j = 0; j < 3; ++j)
    same = same && q.feedforward_us[j] == f(p.feedforward_us[j]) &&
           q.lag_reference_us[j] == f(p.lag_reference_us[j]);
  for (int i = 0; same && i < p.gains.states; ++i) {
    same = same && q.gains.gamma[i] == f(p.gains.gamma[i]) && q.gains.l[i] == f(p.gains.l[i]);
    for (int j = 0; j < p.gains.states; ++j)
      same = same && q.gains.phi[i][j] == f(p.gains.phi[i][j]);
  }
  for (std::size_t i = 0; same && i < r.terms; ++i) {
    const tsk::Term<double>& a = r.term[i];
    const tsk::Term<float>& b = h.term[i];
    same = a.shape == b.shape && f(a.a) == b.a && f(a.b) == b.b && f(a.c) == b.c && f(a.d) == b.d &&
           f(a.height) == b.height;
    for (std::size_t g = 0; same && g < r.gains; ++g) same = f(r.gain[i][g]) == h.gain[i][g];
  }
  if (!same) {
    const fs::path fresh = fs::absolute("pdc_tsk_model.hpp");
    std::ofstream(fresh) << header(pdc);
    FAIL() << "firmware/core/models/pdc_tsk_model.hpp does not hold controllers/pdc_tsk.toml's "
           << "design; the expected header is " << fresh;
  }
}

}  // namespace
