#pragma once
// The plant's state and what the sensor models and the run log read off it each tick.

namespace twip::sim {

// Generalised coordinates q = [theta_w, theta_b, psi] and their rates (DESIGN.md section 3).
// theta_w is the mean of the two wheels: left = theta_w - k psi, right = theta_w + k psi with
// k = track / (2 r) (YawTermsT).
struct PlantState {
  double theta_w = 0.0;   // rad, absolute wheel rotation, forward positive
  double theta_b = 0.0;   // rad, body pitch from vertical, forward positive
  double dtheta_w = 0.0;  // rad/s
  double dtheta_b = 0.0;  // rad/s
  double psi = 0.0;       // rad, heading, counter-clockwise seen from above (turning left)
  double dpsi = 0.0;      // rad/s
};

// Derived quantities at the current state, for sensors and logs.
struct PlantKinematics {
  double x_m = 0.0;                // wheel-centre x (world)
  double z_m = 0.0;                // wheel-centre z (world)
  double contact_x_m = 0.0;        // x of the wheel-ground contact point
  double alpha_rad = 0.0;          // slope under the wheel (direction of the wheel-centre path)
  double ddtheta_w_radps2 = 0.0;   // wheel angular acceleration over the last substep
  double ddtheta_b_radps2 = 0.0;   // body angular acceleration over the last substep
  double axle_accel_x_mps2 = 0.0;  // world acceleration of the axle (wheel centre)
  double axle_accel_z_mps2 = 0.0;
  double axle_lateral_accel_mps2 = 0.0;  // the turn's centripetal acceleration v dpsi, left positive
  double wheel_yaw_angle_rad = 0.0;  // k psi: the right wheel's lead on theta_w (the left's lag)
  double wheel_yaw_rate_radps = 0.0; // k dpsi
  double plane_x_m = 0.0;            // horizontal track of the axle centre: integral of the
  double plane_y_m = 0.0;            // path speed r dtheta_w along the heading (for plots)
};

}  // namespace twip::sim
