// sim/rk4.hpp — classical fixed-step fourth-order Runge–Kutta, for any state with + and scalar *.
#ifndef SIM_RK4_HPP
#define SIM_RK4_HPP

namespace sim {

/// One step of size h from x; f(x) returns dx/dt (time-invariant within the step: inputs are
/// held by the zero-order hold, so the derivative depends on the state only).
template <typename State, typename F>
State rk4_step(const State& x, double h, F&& f) {
  const State k1 = f(x);
  const State k2 = f(x + k1 * (0.5 * h));
  const State k3 = f(x + k2 * (0.5 * h));
  const State k4 = f(x + k3 * h);
  return x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
}

}  // namespace sim

#endif  // SIM_RK4_HPP
