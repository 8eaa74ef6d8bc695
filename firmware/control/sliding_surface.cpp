#include "firmware/control/sliding_surface.hpp"

#include <cmath>

#include "firmware/model/twip_model.hpp"

namespace twip {
namespace {

constexpr float kHalfPi = 1.57079633f;

// Design and checks run once at configuration: double keeps the paper's c exact.
struct Upright {
  InertiaTermsT<double> m;
  UprightLinearT<double> lin;
};

Upright upright(const RobotParams& robot) {
  const auto m = InertiaTermsT<double>::from(robot.as<double>());
  return Upright{m, UprightLinearT<double>::from(m)};
}

ZeroDynamics zero_dynamics(const Upright& u, double c1, double c2, double c3) {
  const double k = c2 * u.lin.g1 + u.lin.g2;
  const double d1 = -u.m.n12 / (u.lin.mbar * k);
  return ZeroDynamics{(c1 * u.lin.g1 + c3 * u.lin.g2) / k, d1, c3 * d1};
}

}  // namespace

ZeroDynamics paper_zero_dynamics() {
  const SurfaceGains paper{};
  return zero_dynamics(upright(RobotParams{}), paper.c1, paper.c2, paper.c3);
}

SurfaceGains surface_for_robot(const RobotParams& robot, const ZeroDynamics& target) {
  const Upright u = upright(robot);
  const double k = -u.m.n12 / (u.lin.mbar * target.d1);
  const double c3 = target.d0 / target.d1;
  SurfaceGains c;
  c.c1 = static_cast<float>((k * target.d2 - c3 * u.lin.g2) / u.lin.g1);
  c.c2 = static_cast<float>((k - u.lin.g2) / u.lin.g1);
  c.c3 = static_cast<float>(c3);
  return c;
}

SurfaceCheck check_surface(const RobotParams& robot, const SurfaceGains& c) {
  const Upright u = upright(robot);
  const double c2 = c.c2;
  const double k = c2 * u.lin.g1 + u.lin.g2;
  // c g-hat(th) is proportional to (m11 - c2 m22) + (1 - c2) m12 cos(th) (twip_model.hpp).
  const double a = u.m.m11 - c2 * u.m.m22;
  const double b = (1.0 - c2) * u.m.m12;
  const double cos_zero = b != 0.0 ? -a / b : 2.0;
  // acos(cos_zero) as atan2, which the firmware links anyway (the attitude estimator's).
  const float c0 = static_cast<float>(cos_zero);
  SurfaceCheck out;
  out.c2_singular = static_cast<float>((u.m.m11 + u.m.m12) / (u.m.m22 + u.m.m12));
  out.c1_min = static_cast<float>(static_cast<double>(c.c3) * (u.lin.g2 - k) / -u.lin.g1);
  out.cg_upright = static_cast<float>(k);
  out.singular_tilt_rad = cos_zero >= 0.0 && cos_zero <= 1.0 ? std::atan2(std::sqrt(1.0f - c0 * c0), c0) : kHalfPi;
  out.zero = k != 0.0 ? zero_dynamics(u, c.c1, c2, c.c3) : ZeroDynamics{0.0, 0.0, 0.0};
  return out;
}

const char* surface_fault(const SurfaceCheck& check, const SurfaceGains& c, float min_singular_tilt_rad) {
  if (!(c.c2 > check.c2_singular)) return "c2";
  if (!(check.singular_tilt_rad >= min_singular_tilt_rad)) return "c2";
  if (!(c.c3 > 0.0f)) return "c3";
  if (!(c.c1 > check.c1_min)) return "c1";
  return nullptr;
}

}  // namespace twip
