// drivers/imu_sample.hpp — one IMU reading as the loop sees it, and how the IMU sits on the bar.
#ifndef FW_DRIVERS_IMU_SAMPLE_HPP
#define FW_DRIVERS_IMU_SAMPLE_HPP

#include <cstdint>

namespace fw {

/// Scaled reading in SI units plus the raw words it came from (ax ay az temp gx gy gz, as the
/// MPU6050 orders them), kept for plausibility checks and logging.
struct ImuSample {
  float accel_m_s2[3] = {0.0f, 0.0f, 0.0f};
  float gyro_rad_s[3] = {0.0f, 0.0f, 0.0f};  // bias already removed
  float temp_c = 0.0f;
  std::int16_t raw[7] = {0, 0, 0, 0, 0, 0, 0};
};

/// Which sensor axes measure the bar's pitch. Default mounting: x along the bar towards rotor 1,
/// z up when level, θ > 0 when rotor 1's end rises. Gravity's reaction (+1 g up) then reads
/// a_x = +g sin θ, a_z = g cos θ, so θ_acc = atan2(a_x, a_z); rotor 1 rising turns x towards z,
/// a rotation about -y, so θ' = -g_y. (The simulator uses the same convention.) A wrong sign
/// here is the classic first-power-up mistake: see the README's sign check.
struct ImuMounting {
  std::uint8_t gyro_axis = 1;
  float gyro_sign = -1.0f;
  std::uint8_t along_axis = 0;  // accelerometer axis along the bar
  float along_sign = 1.0f;
  std::uint8_t up_axis = 2;  // accelerometer axis normal to the bar, up when level
};

}  // namespace fw

#endif  // FW_DRIVERS_IMU_SAMPLE_HPP
