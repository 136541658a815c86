// The disturbance set the golden-result and accuracy tests add to a scenario: a torque impulse,
// a payload step and a sensor dropout, one after the other.
#ifndef TESTS_SIM_TEST_DISTURBANCES_HPP
#define TESTS_SIM_TEST_DISTURBANCES_HPP

#include "sim/config.hpp"

inline void add_test_disturbances(sim::DisturbanceSpec& d) {
  d.torque_impulses.push_back({2.0, 0.1, 0.05});
  d.payload_steps.push_back({3.0, 0.02, 0.15});
  d.sensor_dropouts.push_back({4.0, 0.2, sim::DropoutMode::Hold});
}

#endif  // TESTS_SIM_TEST_DISTURBANCES_HPP
