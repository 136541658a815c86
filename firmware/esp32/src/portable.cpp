// portable.cpp — the portable firmware compiled into the PlatformIO build as one unit.
//
// PlatformIO compiles only src/; the loop logic, drivers and link codec live in firmware/ so
// the host tests and the simulator share them. Including them here keeps the build to one
// platformio.ini line (-I..) instead of source filters that reach outside the project. The
// host build compiles this same file (tests/firmware) to catch name clashes between the parts.
#include "core/control_cycle.cpp"
#include "core/flight_computer.cpp"
#include "core/imu_monitor.cpp"
#include "core/params.cpp"
#include "core/supervisor.cpp"
#include "drivers/calibration_store.cpp"
#include "drivers/esc.cpp"
#include "drivers/esc_calibration.cpp"
#include "drivers/mpu6050.cpp"
#include "link/command.cpp"
#include "link/telemetry.cpp"
