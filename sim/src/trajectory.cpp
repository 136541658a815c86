#include "sim/trajectory.hpp"

#include <cmath>
#include <utility>

#include "sim/units.hpp"

namespace sim {

Trajectory::Trajectory(TrajectorySpec spec) : spec_(std::move(spec)) {
  double from = spec_.initial_rad;
  for (const Move& m : spec_.moves) {
    from_.push_back(from);
    from = m.target_rad;
  }
}

double Trajectory::reference_rad(double t) const noexcept {
  double r = spec_.initial_rad;
  for (std::size_t i = 0; i < spec_.moves.size(); ++i) {
    const Move& m = spec_.moves[i];
    if (t < m.start_s) break;
    r = control::move_position(m.shape, from_[i], m.target_rad, m.duration_s, t - m.start_s);
  }
  return r;
}

double Trajectory::velocity_rad_s(double t) const noexcept {
  for (std::size_t i = 0; i < spec_.moves.size(); ++i) {
    const Move& m = spec_.moves[i];
    if (m.shape == MoveShape::Step || t < m.start_s || t > m.start_s + m.duration_s) continue;
    const double tau = (t - m.start_s) / m.duration_s;
    return (m.target_rad - from_[i]) / m.duration_s * shape_velocity(m.shape, tau);
  }
  return 0.0;
}

double Trajectory::last_move_start_s() const noexcept {
  return spec_.moves.empty() ? 0.0 : spec_.moves.back().start_s;
}
double Trajectory::last_move_from_rad() const noexcept {
  return spec_.moves.empty() ? spec_.initial_rad : from_.back();
}
double Trajectory::final_rad() const noexcept {
  return spec_.moves.empty() ? spec_.initial_rad : spec_.moves.back().target_rad;
}

void validate(const TrajectorySpec& t, Issues& issues, const std::string& prefix) {
  check_range(issues, prefix + ".initial_deg", rad_to_deg(t.initial_rad), -45.0, 45.0, "deg");
  double busy_until = 0.0;
  for (std::size_t i = 0; i < t.moves.size(); ++i) {
    const Move& m = t.moves[i];
    const std::string k = prefix + ".move." + std::to_string(i) + ".";
    check_range(issues, k + "target_deg", rad_to_deg(m.target_rad), -45.0, 45.0, "deg");
    check_range(issues, k + "start_s", m.start_s, 0.0, 1e5, "s");
    if (m.shape != MoveShape::Step)
      check_range(issues, k + "duration_s", m.duration_s, 0.01, 1e4, "s");
    if (m.start_s < busy_until) {
      issues.push_back({k + "start_s", "moves overlap: starts before the previous move ends"});
    }
    busy_until = m.start_s + (m.shape == MoveShape::Step ? 0.0 : m.duration_s);
  }
}

const char* to_string(MoveShape s) noexcept {
  switch (s) {
    case MoveShape::Parabolic: return "parabolic";
    case MoveShape::Cubic: return "cubic";
    case MoveShape::Step: return "step";
  }
  return "unknown";
}

}  // namespace sim
