#include "sim_host/mujoco/mujoco_plant.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>

#include "sim_host/mujoco/ground_grid.hpp"
#include "sim_host/mujoco/mjcf_model.hpp"

namespace twip::sim {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("MuJoCo plant: " + what);
}

// MuJoCo's default warning handler appends to MUJOCO_LOG.TXT in the working directory;
// a warning here is a one-line message on stderr instead (the plant also checks the
// instability counter after every step).
void warn_to_stderr(const char* msg) { std::fprintf(stderr, "MuJoCo warning: %s\n", msg); }

void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = warn_to_stderr; });
}

mjModel* compile(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "twip.xml";
  require(mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) == 0, "cannot make the VFS file");
  const int i = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char err[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), err, sizeof err);
  mj_deleteVFS(vfs.get());
  require(m != nullptr, std::string("the generated MJCF does not compile: ") + err);
  return m;
}

int id_of(const mjModel* m, int type, const char* name) {
  const int id = mj_name2id(m, type, name);
  require(id >= 0, std::string("model has no ") + name);
  return id;
}

// q = q1 * q2 (MuJoCo's w, x, y, z).
std::array<double, 4> quat_mul(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  std::array<double, 4> q{};
  mju_mulQuat(q.data(), a.data(), b.data());
  return q;
}

// The axle centre's speed in its wheels' plane (the plane normal to the axle), signed by the
// horizontal heading: a wheel rolling without slip moves its centre at r times its absolute
// rate, so this is r dtheta_w then; a spinning wheel adds nothing to it. R: the chassis's
// rotation (row-major, column j is the body's axis j in the world), v its world velocity.
double wheel_plane_speed(const double (&R)[9], const std::array<double, 3>& vel) {
  const double* v = vel.data();
  const double along_axle = v[0] * R[1] + v[1] * R[4] + v[2] * R[7];
  const double p[3] = {v[0] - along_axle * R[1], v[1] - along_axle * R[4], v[2] - along_axle * R[7]};
  const double speed = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  return p[0] * R[0] + p[1] * R[3] >= 0.0 ? speed : -speed;
}

double wheel_plane_speed(const ChassisMotion& c) {
  double R[9];
  mju_quat2Mat(R, c.quat.data());
  return wheel_plane_speed(R, c.vel);
}

}  // namespace

struct MujocoPlant::Mj {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  mjData* scratch = nullptr;  // energy_j() evaluates forward dynamics here, leaving d as stepped
  bool free = false;
  int chassis = -1, ground = -1, ground_right = -1;  // the plane twice, or the two strips
  int q_root = 0, v_root = 0, q_left = 0, q_right = 0, v_left = 0, v_right = 0;
  int gyro = 0, accel = 0;
  ~Mj() {
    if (scratch) mj_deleteData(scratch);
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

MujocoPlant::MujocoPlant(const PlantConfig& config, double initial_contact_x_m, const PlantState& initial)
    : config_(config), mj_(std::make_unique<Mj>()) {
  install_handlers();
  const MujocoParams& p = config.mujoco;
  if (const char* bad = p.validate()) require(false, std::string("mujoco parameter ") + bad + " is invalid");
  require(p.wheel_width_m < config.robot.track_m, "mujoco parameter wheel_width_m must be below the robot's track");
  const double ratio = config.tick_s / p.timestep_s;
  steps_per_tick_ = static_cast<int>(std::llround(ratio));
  require(steps_per_tick_ >= 1 && std::fabs(ratio - steps_per_tick_) < 1e-9,
          "timestep_s must divide the control tick");
  // The planar plant validates the robot, motors, terrain (eq 12/13) and the initial state,
  // and places the wheel centre on the path of the same ground.
  PlantConfig planar = config;
  planar.model = DynamicsModel::kTerrain;
  const TwipPlant placement(planar, initial_contact_x_m, initial);
  const MotorParams& mot = config.motor;
  lag_factor_ = mot.lag_tau_s > 0.0 ? -std::expm1(-config.tick_s / mot.lag_tau_s) : 1.0;

  const GroundGrid ground = ground_grid(config.terrain, p, config.robot.track_m, initial_contact_x_m);
  for (std::size_t w = 0; w < 2; ++w) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double y = ground.strips[w].y_m;
    strip_y_m_[w] = ground.plane ? std::array<double, 2>{-kInf, kInf}
                                 : std::array<double, 2>{y - ground.half_width_m, y + ground.half_width_m};
  }
  Mj& mj = *mj_;
  mj.m = compile(mjcf_model(config, ground));
  mjModel* m = mj.m;
  if (!ground.plane) {
    for (std::size_t w = 0; w < 2; ++w) {
      const std::vector<float> z = mjcf_hfield_data(ground.strips[w]);
      const int h = static_cast<int>(w);
      require(m->hfield_nrow[h] * m->hfield_ncol[h] == static_cast<int>(z.size()), "height field size mismatch");
      std::copy(z.begin(), z.end(), m->hfield_data + m->hfield_adr[h]);
    }
  }
  mj.d = mj_makeData(m);
  mj.scratch = mj_makeData(m);
  mj.chassis = id_of(m, mjOBJ_BODY, kMjChassis);
  if (ground.plane) {
    mj.ground = mj.ground_right = id_of(m, mjOBJ_GEOM, kMjGround);
  } else {
    mj.ground = id_of(m, mjOBJ_GEOM, kMjGroundLeft);
    mj.ground_right = id_of(m, mjOBJ_GEOM, kMjGroundRight);
  }
  mj.free = p.free_body;
  const int root = m->body_jntadr[mj.chassis];
  const int left = id_of(m, mjOBJ_JOINT, kMjHingeLeft), right = id_of(m, mjOBJ_JOINT, kMjHingeRight);
  mj.q_root = m->jnt_qposadr[root];
  mj.v_root = m->jnt_dofadr[root];
  mj.q_left = m->jnt_qposadr[left];
  mj.q_right = m->jnt_qposadr[right];
  mj.v_left = m->jnt_dofadr[left];
  mj.v_right = m->jnt_dofadr[right];
  mj.gyro = m->sensor_adr[id_of(m, mjOBJ_SENSOR, "gyro")];
  mj.accel = m->sensor_adr[id_of(m, mjOBJ_SENSOR, "accel")];

  // Pose: the axle parallel to the ground across (roll = cross slope), pitched by theta_b,
  // hinges at -theta_b so that theta_w starts at 0 (phi = theta_w - theta_b).
  mjData* d = mj.d;
  const PlantKinematics& k0 = placement.kinematics();
  const double c = p.cross_slope_rad;
  const auto q = quat_mul({std::cos(0.5 * c), std::sin(0.5 * c), 0.0, 0.0},
                          {std::cos(0.5 * initial.theta_b), 0.0, std::sin(0.5 * initial.theta_b), 0.0});
  double* qr = d->qpos + mj.q_root;
  if (mj.free) {
    qr[0] = k0.x_m;
    qr[1] = 0.0;
    qr[2] = k0.z_m;
    for (int i = 0; i < 4; ++i) qr[3 + i] = q[static_cast<std::size_t>(i)];
  } else {
    qr[0] = k0.x_m;
    qr[1] = k0.z_m;
    qr[2] = initial.theta_b;
  }
  d->qpos[mj.q_left] = d->qpos[mj.q_right] = initial.theta_w - initial.theta_b;
  // Touch down: start 5 mm low, then lift by the deepest penetration MuJoCo reports, so the
  // tyres just touch the ground as MuJoCo's geometry has it (hfield facets, cross slope).
  const int qz = mj.free ? 2 : 1;
  qr[qz] -= 0.005;
  for (int it = 0; it < 3; ++it) {
    mj_forward(m, d);
    double deepest = 0.0;
    for (int i = 0; i < d->ncon; ++i) deepest = std::min(deepest, d->contact[i].dist);
    qr[qz] -= deepest;
  }
  const double v = config.robot.r * initial.dtheta_w;
  double* vr = d->qvel + mj.v_root;
  vr[0] = v * std::cos(k0.alpha_rad);
  if (mj.free) {
    vr[2] = v * std::sin(k0.alpha_rad);
    vr[4] = initial.dtheta_b;  // free joint: angular velocity in the body frame
  } else {
    vr[1] = v * std::sin(k0.alpha_rad);
    vr[2] = initial.dtheta_b;
  }
  d->qvel[mj.v_left] = d->qvel[mj.v_right] = initial.dtheta_w - initial.dtheta_b;
  mj_forward(m, d);
  kin_ = k0;
  start_x_m_ = k0.x_m;
  travel_m_ = config.robot.r * initial.theta_w;
  last_chassis_ = chassis();  // no change over the (absent) previous tick
  read_state(velocities());
  kin_.ddtheta_w_radps2 = kin_.ddtheta_b_radps2 = kin_.axle_accel_x_mps2 = kin_.axle_accel_z_mps2 = 0.0;
}

MujocoPlant::~MujocoPlant() = default;

double MujocoPlant::time_s() const { return mj_->d->time; }

ChassisMotion MujocoPlant::chassis() const {
  const Mj& mj = *mj_;
  const double* q = mj.d->qpos + mj.q_root;
  const double* v = mj.d->qvel + mj.v_root;
  ChassisMotion c{};
  if (mj.free) {
    c.pos = {q[0], q[1], q[2]};
    c.quat = {q[3], q[4], q[5], q[6]};
    c.vel = {v[0], v[1], v[2]};
    c.omega = {v[3], v[4], v[5]};
  } else {
    c.pos = {q[0], 0.0, q[1]};
    c.quat = {std::cos(0.5 * q[2]), 0.0, std::sin(0.5 * q[2]), 0.0};
    c.vel = {v[0], 0.0, v[1]};
    c.omega = {0.0, v[2], 0.0};
  }
  return c;
}

std::array<double, 4> MujocoPlant::velocities() const {
  const mjData* d = mj_->d;
  const ChassisMotion c = chassis();
  const double dtb = c.omega[1];
  const double dphi = 0.5 * (d->qvel[mj_->v_left] + d->qvel[mj_->v_right]);
  return {c.vel[0] * std::cos(pose_.yaw_rad) + c.vel[1] * std::sin(pose_.yaw_rad), c.vel[2], dtb, dtb + dphi};
}

void MujocoPlant::read_state(const std::array<double, 4>& v0) {
  const Mj& mj = *mj_;
  const mjData* d = mj.d;
  const ChassisMotion cm = chassis();
  const double* q = cm.pos.data();
  double R[9];
  mju_quat2Mat(R, cm.quat.data());  // row-major: column j is the body's axis j in the world
  const double yaw = std::atan2(R[3], R[0]);
  const double hx = std::cos(yaw), hy = std::sin(yaw);
  const double ez_h = R[2] * hx + R[5] * hy, ez_l = -R[2] * hy + R[5] * hx, ez_up = R[8];
  const double phi = 0.5 * (d->qpos[mj.q_left] + d->qpos[mj.q_right]);
  const double* w = cm.omega.data();
  state_.theta_b = std::atan2(ez_h, ez_up);
  state_.dtheta_b = w[1];
  state_.theta_w = state_.theta_b + phi;
  state_.dtheta_w = w[1] + 0.5 * (d->qvel[mj.v_left] + d->qvel[mj.v_right]);

  // Heading for the sensors: the IMU's yaw rate and each wheel's encoder lead (the right
  // wheel's angle over the mean), as the planar plant reports k psi (plant_state.hpp). With
  // slip the encoders' difference is the wheels', not k psi: what a real robot's would read.
  double turn = yaw - pose_.yaw_rad;
  while (turn > std::numbers::pi) turn -= 2.0 * std::numbers::pi;
  while (turn < -std::numbers::pi) turn += 2.0 * std::numbers::pi;
  state_.psi += turn;  // unwrapped across +-pi
  state_.dpsi = w[2];
  kin_.wheel_yaw_angle_rad = 0.5 * (d->qpos[mj.q_right] - d->qpos[mj.q_left]);
  kin_.wheel_yaw_rate_radps = 0.5 * (d->qvel[mj.v_right] - d->qvel[mj.v_left]);

  pose_.y_m = q[1];
  pose_.yaw_rad = yaw;
  pose_.roll_rad = std::atan2(-ez_l, ez_up);
  pose_.droll_radps = w[0];
  pose_.dyaw_radps = w[2];
  const double half = 0.5 * config_.robot.track_m;
  pose_.wheel_z_m = {q[2] + R[7] * half, q[2] - R[7] * half};
  pose_.wheel_y_m = {q[1] + R[4] * half, q[1] - R[4] * half};
  pose_.off_ground_side = false;
  for (std::size_t i = 0; i < 2; ++i)
    if (pose_.wheel_y_m[i] < strip_y_m_[i][0] || pose_.wheel_y_m[i] > strip_y_m_[i][1]) pose_.off_ground_side = true;
  kin_.plane_x_m = q[0] - start_x_m_;
  kin_.plane_y_m = q[1];

  kin_.x_m = q[0];
  kin_.z_m = q[2];
  // The contacts of the last step's start: mean normal (pointing up) and mean point.
  double nx = 0.0, ny = 0.0, nz = 0.0, cx = 0.0;
  int n = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool g1 = c.geom1 == mj.ground || c.geom1 == mj.ground_right;
    const bool g2 = c.geom2 == mj.ground || c.geom2 == mj.ground_right;
    if (!g1 && !g2) continue;
    const double s = g1 ? 1.0 : -1.0;
    nx += s * c.frame[0];
    ny += s * c.frame[1];
    nz += s * c.frame[2];
    cx += c.pos[0];
    ++n;
  }
  pose_.contacts = n;
  pose_.travel_m = travel_m_;
  pose_.travel_speed_mps = wheel_plane_speed(R, cm.vel);
  if (n > 0) {
    kin_.alpha_rad = std::atan2(-(nx * hx + ny * hy), nz);
    kin_.contact_x_m = cx / n;
  }
  const double dt = config_.tick_s;
  // IMU truth: f = R^T (a - g_vec), g_vec = (0, 0, -g); R's column j is body axis j.
  const double a[3] = {(cm.vel[0] - last_chassis_.vel[0]) / dt, (cm.vel[1] - last_chassis_.vel[1]) / dt,
                       (cm.vel[2] - last_chassis_.vel[2]) / dt + config_.robot.g};
  for (std::size_t j = 0; j < 3; ++j) {
    body_.rate_radps[j] = cm.omega[j];
    body_.rate_accel_radps2[j] = (cm.omega[j] - last_chassis_.omega[j]) / dt;
    body_.axle_specific_force_mps2[j] = R[j] * a[0] + R[3 + j] * a[1] + R[6 + j] * a[2];
  }
  last_chassis_ = cm;
  const std::array<double, 4> v1 = velocities();
  kin_.axle_accel_x_mps2 = (v1[0] - v0[0]) / dt;
  kin_.axle_accel_z_mps2 = (v1[1] - v0[1]) / dt;
  kin_.ddtheta_b_radps2 = (v1[2] - v0[2]) / dt;
  kin_.ddtheta_w_radps2 = (v1[3] - v0[3]) / dt;
}

void MujocoPlant::step(const std::array<double, 2>& tau_cmd_nm) {
  const double limit = config_.motor.torque_limit_nm;
  for (std::size_t i = 0; i < 2; ++i) {
    const double sat = std::clamp(tau_cmd_nm[i], -limit, limit);
    lagged_nm_[i] += lag_factor_ * (sat - lagged_nm_[i]);
    applied_nm_[i] = lagged_nm_[i];
  }
  mjData* d = mj_->d;
  d->ctrl[0] = lagged_nm_[0];
  d->ctrl[1] = lagged_nm_[1];
  const std::array<double, 4> v0 = velocities();
  // Euler: each step moves the chassis by timestep x its new velocity, so the travel sums the same.
  for (int i = 0; i < steps_per_tick_; ++i) {
    mj_step(mj_->m, d);
    travel_m_ += mj_->m->opt.timestep * wheel_plane_speed(chassis());
  }
  if (d->warning[mjWARN_BADQACC].number > 0)
    throw std::runtime_error("MuJoCo plant: simulation unstable (bad acceleration) at t = " +
                             std::to_string(d->time) + " s");
  read_state(v0);
}

double MujocoPlant::energy_j() const {
  mj_copyData(mj_->scratch, mj_->m, mj_->d);
  mj_forward(mj_->m, mj_->scratch);
  return mj_->scratch->energy[0] + mj_->scratch->energy[1];
}

MujocoPlant::BodyInertia MujocoPlant::body(const char* name) const {
  const mjModel* m = mj_->m;
  const int b = id_of(m, mjOBJ_BODY, name);
  BodyInertia out{};
  out.mass_kg = m->body_mass[b];
  for (int i = 0; i < 3; ++i) {
    out.com_m[static_cast<std::size_t>(i)] = m->body_ipos[3 * b + i];
    out.inertia[static_cast<std::size_t>(i)] = m->body_inertia[3 * b + i];
    out.pos_m[static_cast<std::size_t>(i)] = m->body_pos[3 * b + i];
  }
  return out;
}

std::array<double, 3> MujocoPlant::mj_gyro() const {
  const double* s = mj_->d->sensordata + mj_->gyro;
  return {s[0], s[1], s[2]};
}

std::array<double, 3> MujocoPlant::mj_accel() const {
  const double* s = mj_->d->sensordata + mj_->accel;
  return {s[0], s[1], s[2]};
}

}  // namespace twip::sim
