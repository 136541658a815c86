// sim/trajectory.hpp — reference angle as a function of time (docs/plant.md §9).
//
// A trajectory is an initial angle and a sequence of moves; between moves the reference holds.
// With Δ = θf − θ0, τ = (t − t_start)/tf:
//   parabolic (default, the paper's): θ0 + 2Δτ² for τ ≤ ½, θf − 2Δ(1 − τ)² for τ > ½
//                                     (peak velocity 2Δ/tf at tf/2, |θ''| = 4Δ/tf²)
//   cubic (smooth start and stop):    θ0 + Δ(3τ² − 2τ³)  (peak velocity 1.5Δ/tf at tf/2)
//   step:                             θf from t_start on (duration ignored)
#ifndef SIM_TRAJECTORY_HPP
#define SIM_TRAJECTORY_HPP

#include <string>
#include <vector>

#include "sim/issue.hpp"

namespace sim {

enum class MoveShape { Parabolic, Cubic, Step };

struct Move {
  double start_s = 1.0;     ///< when the move begins [s]
  double target_rad = 0.0;  ///< θf
  double duration_s = 1.7;  ///< tf (ignored for steps)
  MoveShape shape = MoveShape::Parabolic;
};

struct TrajectorySpec {
  double initial_rad = 0.0;
  std::vector<Move> moves;
};

class Trajectory {
 public:
  explicit Trajectory(TrajectorySpec spec);
  double reference_rad(double t_s) const noexcept;
  double velocity_rad_s(double t_s) const noexcept;
  /// Start time of the last move (t0 of the metrics), 0 when there is none.
  double last_move_start_s() const noexcept;
  /// θ0 and θf of the last move (both the initial angle when there is none).
  double last_move_from_rad() const noexcept;
  double final_rad() const noexcept;

 private:
  TrajectorySpec spec_;
  std::vector<double> from_;  // θ0 of each move
};

/// Position and velocity of one normalised move shape at τ ∈ [0, 1] for Δ = 1, tf = 1.
double shape_position(MoveShape s, double tau) noexcept;
double shape_velocity(MoveShape s, double tau) noexcept;

void validate(const TrajectorySpec& t, Issues& issues, const std::string& prefix = "trajectory");
const char* to_string(MoveShape s) noexcept;

}  // namespace sim

#endif  // SIM_TRAJECTORY_HPP
