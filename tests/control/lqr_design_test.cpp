#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "firmware/control/lqr_gains.hpp"
#include "firmware/model/twip_model.hpp"
#include "sim_host/tools/lqr_design/gains_header.hpp"
#include "sim_host/tools/lqr_design/lqr_design.hpp"

using namespace twip::lqr;

namespace {
Vec4 paper_q() { return Vec4(5.0, 0.0, 300.0, 0.0); }
}  // namespace

TEST_CASE("the paper's Q = diag(5,0,300,0), R = 10 reproduces its LQR gain within 0.1 %") {
  // GIVEN the paper robot linearised at upright with no wheel damping
  const LinearModel lin = linearise_upright(twip::RobotParamsT<double>{}, 0.0);
  // WHEN the CARE is solved
  const Gain k = lqr_gain(lin, paper_q(), 10.0);
  // THEN |K| = [156.0362, 41.2479, 5.4772, 4.8185] (paper eq 29) to 0.1 %
  const double paper[4] = {156.0362, 41.2479, 5.4772, 4.8185};
  for (int i = 0; i < 4; ++i) CHECK(std::fabs(k(i)) == doctest::Approx(paper[i]).epsilon(1e-3));
  // and in the firmware's sign every gain is positive: tau = +K x_err
  for (int i = 0; i < 4; ++i) CHECK(k(i) > 0.0);
  // and K3 = sqrt(q3 / R) exactly, the signature of an LQR on an integrating state
  CHECK(k(2) == doctest::Approx(std::sqrt(30.0)).epsilon(1e-9));
}

TEST_CASE("the paper's gains need c_w = 0: with c_w = 0.1 the wheel-rate gain moves by > 1 %") {
  const Gain k = lqr_gain(linearise_upright(twip::RobotParamsT<double>{}, 0.1), paper_q(), 10.0);
  CHECK(std::fabs(k(3) - 4.8185) / 4.8185 > 0.01);
}

TEST_CASE("the CARE solution satisfies the Riccati equation and stabilises the loop") {
  const LinearModel lin = linearise_upright(twip::RobotParamsT<double>{}, 0.1);
  const Mat4 q = paper_q().asDiagonal();
  const Mat4 p = solve_care(lin.a, lin.b, q, 10.0);
  const Mat4 res = lin.a.transpose() * p + p * lin.a - p * lin.b * lin.b.transpose() * p / 10.0 + q;
  CHECK(res.norm() < 1e-8 * p.norm());
  CHECK((p - p.transpose()).norm() == doctest::Approx(0.0));
  const Gain k = -(lin.b.transpose() * p) / 10.0;
  const auto eig = (lin.a + lin.b * k).eigenvalues();
  for (int i = 0; i < 4; ++i) CHECK(eig(i).real() < -0.1);
}

TEST_CASE("the solver agrees with the closed-form scalar Riccati solution") {
  // GIVEN x' = a x + b u with a = 2, b = 3 embedded in a decoupled 4-state system
  Mat4 a = -Mat4::Identity();
  a(0, 0) = 2.0;
  Vec4 b(3.0, 0.0, 0.0, 0.0);
  const Mat4 q = Vec4(4.0, 1.0, 1.0, 1.0).asDiagonal();
  const Mat4 p = solve_care(a, b, q, 0.5);
  // THEN p = r (a + sqrt(a^2 + b^2 q / r)) / b^2 and the stable modes get the Lyapunov value q/2
  CHECK(p(0, 0) == doctest::Approx(0.5 * (2.0 + std::sqrt(4.0 + 9.0 * 4.0 / 0.5)) / 9.0));
  CHECK(p(1, 1) == doctest::Approx(0.5));
}

TEST_CASE("the linearised model equals finite differences of the shared nonlinear model") {
  const twip::RobotParamsT<double> params;
  const auto m = twip::InertiaTermsT<double>::from(params);
  const LinearModel lin = linearise_upright(params, params.c_w);
  const double h = 1e-6;
  auto accel = [&](const Vec4& x, double tau) {
    const auto d = twip::twip_affine(m, params.c_w, x(0), x(1), x(3), 0.0);
    return Vec4(x(1), d.f1 + d.g1 * tau, x(3), d.f2 + d.g2 * tau);
  };
  for (int j = 0; j < 4; ++j) {
    Vec4 dx = Vec4::Zero();
    dx(j) = h;
    const Vec4 col = (accel(dx, 0.0) - accel(-dx, 0.0)) / (2.0 * h);
    for (int i = 0; i < 4; ++i) CHECK(lin.a(i, j) == doctest::Approx(col(i)).epsilon(1e-6).scale(1.0));
  }
  const Vec4 bcol = (accel(Vec4::Zero(), h) - accel(Vec4::Zero(), -h)) / (2.0 * h);
  for (int i = 0; i < 4; ++i) CHECK(lin.b(i) == doctest::Approx(bcol(i)).epsilon(1e-6).scale(1.0));
}

TEST_CASE("the checked-in lqr_gains.hpp is the solver's output for the Q, R, c_w it records") {
  Vec4 q;
  for (int i = 0; i < 4; ++i) q(i) = twip::lqr_gains::kQDiag[size_t(i)];
  const Design d = design_for_robot(twip::RobotParamsT<double>{}, q, twip::lqr_gains::kR, twip::lqr_gains::kDampingNmsPerRad);
  for (int i = 0; i < 4; ++i)
    CHECK(twip::lqr_gains::kGain[size_t(i)] == doctest::Approx(d.k(i)).epsilon(1e-6));
  // and the file records the paper's design
  CHECK(q == paper_q());
  CHECK(twip::lqr_gains::kR == 10.0f);
}

TEST_CASE("the rendered header carries the values and the regeneration command") {
  const Design d = design_for_robot(twip::RobotParamsT<double>{}, paper_q(), 10.0, 0.0);
  const std::string text = render_gains_header(d, "lqr_design --q 5,0,300,0 --r 10 --c-w 0");
  CHECK(text.find("GENERATED") != std::string::npos);
  CHECK(text.find("which runs: lqr_design --q 5,0,300,0 --r 10 --c-w 0") != std::string::npos);
  CHECK(text.find("kGain = {156.03") != std::string::npos);
  CHECK(text.find("kRobot{.m_w = 6.62f, .m_b = 26.293f, .I_b = 3.004f,") != std::string::npos);
}

TEST_CASE("the checked-in set records the paper's robot, and that robot gets the set itself") {
  // GIVEN the robot the header says its gains were designed for
  const twip::RobotParams paper{};
  CHECK(same_planar_robot(twip::lqr_gains::kRobot, paper));
  // WHEN a host runner asks for the gains of the paper's robot (its c_w = 0.1 is not designed on)
  const auto k = balance_gain_for(paper);
  // THEN it gets the compiled-in set, the paper's K of eq (29)
  for (size_t i = 0; i < 4; ++i) CHECK(k[i] == twip::lqr_gains::kGain[i]);
  const double paper_k[4] = {156.0362, 41.2479, 5.4772, 4.8185};
  for (size_t i = 0; i < 4; ++i) CHECK(k[i] == doctest::Approx(paper_k[i]).epsilon(1e-3));
}

TEST_CASE("a 20 % heavier body gets its own CARE design, not the paper's K") {
  // GIVEN the paper's robot with m_b x1.2
  twip::RobotParams heavy{};
  heavy.m_b *= 1.2f;
  CHECK_FALSE(same_planar_robot(heavy, twip::lqr_gains::kRobot));
  // WHEN the host runner's gain is asked for
  const auto k = balance_gain_for(heavy);
  // THEN it is the CARE tool's design for that robot with the set's Q, R and c_w
  Vec4 q;
  for (int i = 0; i < 4; ++i) q(i) = twip::lqr_gains::kQDiag[size_t(i)];
  const Design d = design_for_robot(heavy.as<double>(), q, twip::lqr_gains::kR, twip::lqr_gains::kDampingNmsPerRad);
  for (int i = 0; i < 4; ++i) CHECK(k[size_t(i)] == doctest::Approx(d.k(i)).epsilon(1e-6));
  // AND it differs from the paper's K: [159.51, 39.54, 5.477, 4.776] against [156.03, 41.25, 5.477, 4.818]
  MESSAGE("m_b x1.2: K = [" << k[0] << ", " << k[1] << ", " << k[2] << ", " << k[3] << "]");
  CHECK(k[0] > 1.01f * twip::lqr_gains::kGain[0]);
  CHECK(k[1] < 0.99f * twip::lqr_gains::kGain[1]);
  // AND the position gain is still sqrt(q3 / R): it does not depend on the robot
  CHECK(k[2] == doctest::Approx(std::sqrt(30.0)).epsilon(1e-6));
  // AND only the planar fields count: a different yaw inertia or damping keeps the set
  twip::RobotParams yaw_only{};
  yaw_only.I_bz = 1.0f;
  yaw_only.c_w = 0.3f;
  CHECK(balance_gain_for(yaw_only)[0] == twip::lqr_gains::kGain[0]);
}

TEST_CASE("bad weights are refused with a clear error") {
  const LinearModel lin = linearise_upright(twip::RobotParamsT<double>{}, 0.0);
  CHECK_THROWS_AS(solve_care(lin.a, lin.b, paper_q().asDiagonal(), 0.0), std::runtime_error);
  CHECK_THROWS_AS(solve_care(lin.a, lin.b, Mat4::Zero(), 10.0), std::runtime_error);
}

TEST_CASE("the paper's sliding surface c = [15, 6, 0.5, 1] has stable zero dynamics") {
  // GIVEN the linearised model and the boundary-layer SMC in its linear zone,
  // tau = -(cB)^-1 c (A + k I) x, which makes s' = -k s
  for (const double c_w : {0.0, 0.1}) {
    const LinearModel lin = linearise_upright(twip::RobotParamsT<double>{}, c_w);
    const Eigen::RowVector4d c(15.0, 6.0, 0.5, 1.0);
    const double k = 20.0;  // rho / phi of Smc's defaults
    const Mat4 acl = lin.a - lin.b * (c * (lin.a + k * Mat4::Identity())) / (c * lin.b);
    Eigen::Vector4cd eig = acl.eigenvalues();
    std::sort(eig.data(), eig.data() + 4, [](auto x, auto y) { return x.real() < y.real(); });
    // THEN one mode is s itself (-k) and the three on s = 0 are -5.946 +- 4.447i and -0.560
    // whatever the damping c_w (it enters like the input, so it cannot move them)
    CHECK(eig(0).real() == doctest::Approx(-20.0));
    CHECK(eig(1).real() == doctest::Approx(-5.9458).epsilon(1e-4));
    CHECK(std::fabs(eig(1).imag()) == doctest::Approx(4.4467).epsilon(1e-4));
    CHECK(eig(3).real() == doctest::Approx(-0.56045).epsilon(1e-4));
    CHECK(eig(3).imag() == doctest::Approx(0.0));
  }
}
