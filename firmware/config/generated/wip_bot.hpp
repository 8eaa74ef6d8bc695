#pragma once
// Generated from robots/wip-bot.toml by twip-robot-header: do not edit. Regenerate with
//   build/host/sim_host/tools/robot_header/twip-robot-header robots/wip-bot.toml --out FILE.hpp
// (README.md, "Bring up your own robot"). Gains: LQR derived by CARE, sliding surface designed for the robot.

#include <array>
#include <cstdint>

#include "firmware/config/param_table.hpp"

namespace twip::compiled_robot {

inline constexpr const char* kSource = "robots/wip-bot.toml";
inline constexpr uint16_t kSchema = 0x22A0;  // config::table_schema() it was made for

// One value per parameter table row, in table order (param_table.hpp).
inline constexpr std::array<float, config::kParamCount> kValues = {
    6.62f,  // robot.m_w (kg)
    26.293f,  // robot.m_b (kg)
    3.004f,  // robot.I_b (kg m^2)
    0.0189f,  // robot.I_w (kg m^2)
    0.107f,  // robot.r (m)
    0.2953f,  // robot.l_c (m)
    9.8f,  // robot.g (m/s^2)
    0.1f,  // robot.c_w (N m s/rad)
    0.5f,  // robot.track (m)
    0.65f,  // robot.I_bz (kg m^2)
    1.0f,  // motor.left.node_id (-)
    1.0f,  // motor.left.direction (-)
    1.0f,  // motor.left.gear_ratio (-)
    8192.0f,  // motor.left.encoder_cpr (counts)
    2.0f,  // motor.right.node_id (-)
    -1.0f,  // motor.right.direction (-)
    1.0f,  // motor.right.gear_ratio (-)
    8192.0f,  // motor.right.encoder_cpr (counts)
    19.0f,  // motor.torque_limit (N m)
    1000.0f,  // motor.slew (N m/s)
    1.0f,  // motor.odrive (-)
    0.3f,  // motor.heartbeat_timeout (s)
    0.01f,  // telemetry.period (s)
    0.05f,  // imu.height (m)
    0.25f,  // supervisor.balance_entry (rad)
    0.5f,  // supervisor.arm_max_pitch_rate (rad/s)
    0.2f,  // supervisor.arm_max_speed (m/s)
    0.8f,  // supervisor.tilt_limit (rad)
    0.5f,  // supervisor.disarm_hold (s)
    2.0f,  // controller.kind (-)
    156.03365f,  // gains.lqr_k1 (N m/rad)
    41.24722f,  // gains.lqr_k2 (N m s/rad)
    5.477226f,  // gains.lqr_k3 (N m/rad)
    4.8183784f,  // gains.lqr_k4 (N m s/rad)
    15.0f,  // gains.c1 (1/s)
    6.0f,  // gains.c2 (-)
    0.5f,  // gains.c3 (1/s)
    10.0f,  // gains.smc_rho (rad/s^2)
    5.0f,  // gains.smc_epe_rho (rad/s^2)
    0.5f,  // gains.phi (rad/s)
};

}  // namespace twip::compiled_robot
