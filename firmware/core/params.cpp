#include "params.hpp"

#include <cstring>

namespace fw {
namespace {

constexpr ParamInfo kParams[] = {
    {"alpha", &Params::alpha, 0.8f, 0.999f, false},
    {"angle_limit_deg", &Params::angle_limit_deg, 5.0f, 60.0f, false},
    {"arm_level_deg", &Params::arm_level_deg, 0.5f, 15.0f, false},
    {"link_timeout_s", &Params::link_timeout_s, 0.1f, 5.0f, false},
    {"link_loss_s", &Params::link_loss_s, 0.5f, 30.0f, false},
    {"ctrl", &Params::controller, 0.0f, 1.0f, true},
    {"kp", &Params::kp, 0.0f, 100.0f, false},
    {"ki", &Params::ki, 0.0f, 100.0f, false},
    {"kd", &Params::kd, 0.0f, 50.0f, false},
    {"pid_base_pct", &Params::pid_base_pct, 0.0f, 100.0f, false},
    {"pid_limit_pct", &Params::pid_limit_pct, 0.0f, 100.0f, false},
    {"pulse_zero_us", &Params::pulse_zero_us, 1000.0f, 1500.0f, true},
    {"us_per_pct", &Params::us_per_pct, 0.0f, 10.0f, true},
    {"pulse_min_us", &Params::pulse_min_us, 1000.0f, 1300.0f, true},
    {"pulse_max_us", &Params::pulse_max_us, 1100.0f, 2000.0f, true},
    {"stuck_cycles", &Params::stuck_cycles, 2.0f, 250.0f, false},
};

}  // namespace

const ParamInfo* param_table(std::size_t& count) noexcept {
  count = sizeof(kParams) / sizeof(kParams[0]);
  return kParams;
}

const ParamInfo* find_param(const char* name) noexcept {
  for (const ParamInfo& p : kParams) {
    if (std::strcmp(p.name, name) == 0) return &p;
  }
  return nullptr;
}

Result set_param(Params& p, const char* name, float value, bool armed) noexcept {
  const ParamInfo* info = find_param(name);
  if (info == nullptr) return Result::UnknownParam;
  if (!(value >= info->min && value <= info->max)) return Result::OutOfRange;  // NaN too
  if (armed && info->disarmed_only) return Result::WrongState;
  if (info->field == &Params::controller && value != 0.0f && value != 1.0f) {
    return Result::OutOfRange;  // an enumeration, not a dial
  }
  Params next = p;
  next.*(info->field) = value;
  if (!(next.pulse_min_us < next.pulse_max_us)) return Result::OutOfRange;
  p = next;
  return Result::Ok;
}

Result get_param(const Params& p, const char* name, std::size_t& index, float& value) noexcept {
  const ParamInfo* info = find_param(name);
  if (info == nullptr) return Result::UnknownParam;
  index = static_cast<std::size_t>(info - kParams);
  value = p.*(info->field);
  return Result::Ok;
}

}  // namespace fw
