// sim/trajectory.hpp — reference angle as a function of time (docs/plant.md §9).
//
// A trajectory is an initial angle and a sequence of moves; between moves the reference holds.
// Each move is one of control/trajectory.hpp's shapes (parabolic by default, the paper's; cubic;
// step), τ = (t − t_start)/tf.
#ifndef SIM_TRAJECTORY_HPP
#define SIM_TRAJECTORY_HPP

#include <string>
#include <vector>

#include "control/trajectory.hpp"
#include "sim/issue.hpp"

namespace sim {

using control::MoveShape;
using control::shape_position;
using control::shape_velocity;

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

void validate(const TrajectorySpec& t, Issues& issues, const std::string& prefix = "trajectory");
const char* to_string(MoveShape s) noexcept;

}  // namespace sim

#endif  // SIM_TRAJECTORY_HPP
