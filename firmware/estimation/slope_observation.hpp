#pragma once
// The slope EKF's measurement models in impulse form: each model predicts the mean wheel
// torque over a window of duration T from the motion at the window's two ends and a few
// window means, and gives the derivative of that prediction (the EKF's H, eq 25). Templated
// on the scalar so a test can check the analytic Jacobian against finite differences.
//
//   const SlopeObservationT<float> o = observe(model, terms, c_w, window, alpha);
//   // innovation = slope_measurement(model, mean_tau) - o.h;  H = o.dh_dalpha
//
// Why impulse form: eq (2) is exactly the rate of change of the wheel's generalised momentum,
//   tau = d/dt[m12 cos(th_b + a) dth_b + m22 dth_w] + n22 sin a + c_w (dth_w - dth_b),
// (d/dt of the bracket is m12 c ddth_b - m12 s dth_b^2 + m22 ddth_w), so its mean over a
// window needs the rates at the ends only: no differentiator, no lag beyond the window, and
// a rate glitch inside a window does not enter at all.
//
// Which model can see the slope (dh/dalpha for the paper's robot, slope 10 deg, th_b 4.5 deg):
// - kWheelTorque, eq (2) (the default): dh/da = n22 cos a - m12 [sin(th_b+a) dth_b]_0^T / T,
//   34.0 N m/rad at steady motion and never far from n22 = 34.5: 1 deg of slope is 0.60 N m.
// - kPaperBody, eq (24) = eq (1) solved for tau, in impulse form
//     tau = -d/dt[m11 dth_b + m12 cos(th_b + a) dth_w] - m12 sin(th_b + a) dth_b dth_w
//           + n12 sin th_b + c_w (dth_w - dth_b),
//   dh/da = m12 [sin(th_b+a) dth_w]_0^T / T - m12 mean(cos(th_b+a) dth_b dth_w), about
//   m12 sin(th_b + a) ddth_w: 0 at constant speed, 0.42 N m/rad at ddth_w = 2 rad/s^2
//   (0.2 m/s^2), 80 times weaker than eq (2) at best. The slope enters the body equation only
//   through the direction of the axle's acceleration. Kept for comparison with the paper.
// - kTorqueFree, eq (2) - eq (1) (the torque cancels, the measurement is 0): dh/da as eq (2),
//   but a pitch error enters through n12 = 76 N m (0.5 deg of pitch error reads as 1.1 deg of
//   slope) and pitch-rate noise through m11 = 5.3 kg m^2 instead of m12 = 0.83 kg m^2.
//   Useful only when the applied torque is not known.

#include <cmath>
#include <cstdint>

#include "firmware/model/robot_params.hpp"

namespace twip {

enum class SlopeObservationModel : uint8_t {
  kWheelTorque = 0,  // eq (2): measurement = mean applied wheel torque (default)
  kPaperBody = 1,    // eq (24), the paper's: measurement = mean applied wheel torque
  kTorqueFree = 2,   // eq (2) - eq (1): measurement = 0
};

// The motion over one window, as the models need it. Means are over the window's ticks.
template <typename T>
struct SlopeWindowT {
  T duration_s;                      // window length T
  T theta_b0, dtheta_b0, dtheta_w0;  // rad, rad/s: at the window start
  T theta_b1, dtheta_b1, dtheta_w1;  // rad, rad/s: at the window end
  T mean_dphi;                       // rad/s, mean of dth_w - dth_b
  T mean_sin_theta_b;                // mean of sin th_b
  T mean_sin_rates;                  // rad^2/s^2, mean of sin(th_b) dth_b dth_w
  T mean_cos_rates;                  // rad^2/s^2, mean of cos(th_b) dth_b dth_w
};

template <typename T>
struct SlopeObservationT {
  T h;          // predicted measurement, N m
  T dh_dalpha;  // N m/rad
};

// The value the model compares its prediction with.
template <typename T>
T slope_measurement(SlopeObservationModel model, T mean_tau) {
  return model == SlopeObservationModel::kTorqueFree ? T(0) : mean_tau;
}

// cos and sin of th_b + a at a window's two end samples: the impulse forms and the momenta
// at the ends share them (the EKF's window close evaluates both at one slope).
template <typename T>
struct SlopeEndAnglesT {
  T c0, s0;  // at the window start
  T c1, s1;  // at the window end
};

template <typename T>
SlopeEndAnglesT<T> end_angles(const SlopeWindowT<T>& w, T a) {
  using std::cos;
  using std::sin;
  return {cos(w.theta_b0 + a), sin(w.theta_b0 + a), cos(w.theta_b1 + a), sin(w.theta_b1 + a)};
}

// eq (2) in impulse form; `e` = end_angles(w, a).
template <typename T>
SlopeObservationT<T> observe_wheel(const InertiaTermsT<T>& k, T c_w, const SlopeWindowT<T>& w, T a,
                                   const SlopeEndAnglesT<T>& e) {
  using std::cos;
  using std::sin;
  const T inv_t = T(1) / w.duration_s;
  const T dp = k.m12 * (e.c1 * w.dtheta_b1 - e.c0 * w.dtheta_b0) + k.m22 * (w.dtheta_w1 - w.dtheta_w0);
  const T ddp = -k.m12 * (e.s1 * w.dtheta_b1 - e.s0 * w.dtheta_b0);
  return {dp * inv_t + k.n22 * sin(a) + c_w * w.mean_dphi, ddp * inv_t + k.n22 * cos(a)};
}

// eq (1) solved for tau (the paper's eq 24) in impulse form; sin(th_b + a) expanded so the
// window means of sin th_b and cos th_b times dth_b dth_w carry it exactly; `e` = end_angles(w, a).
template <typename T>
SlopeObservationT<T> observe_body(const InertiaTermsT<T>& k, T c_w, const SlopeWindowT<T>& w, T a,
                                  const SlopeEndAnglesT<T>& e) {
  using std::cos;
  using std::sin;
  const T inv_t = T(1) / w.duration_s;
  const T ca = cos(a);
  const T sa = sin(a);
  const T dp = k.m11 * (w.dtheta_b1 - w.dtheta_b0) + k.m12 * (e.c1 * w.dtheta_w1 - e.c0 * w.dtheta_w0);
  const T ddp = -k.m12 * (e.s1 * w.dtheta_w1 - e.s0 * w.dtheta_w0);
  const T coriolis = k.m12 * (ca * w.mean_sin_rates + sa * w.mean_cos_rates);
  const T dcoriolis = k.m12 * (-sa * w.mean_sin_rates + ca * w.mean_cos_rates);
  return {-dp * inv_t - coriolis + k.n12 * w.mean_sin_theta_b + c_w * w.mean_dphi,
          -ddp * inv_t - dcoriolis};
}

// The model's prediction at slope `alpha`; `e` = end_angles(w, alpha).
template <typename T>
SlopeObservationT<T> observe(SlopeObservationModel model, const InertiaTermsT<T>& k, T c_w,
                             const SlopeWindowT<T>& w, T alpha, const SlopeEndAnglesT<T>& e) {
  switch (model) {
    case SlopeObservationModel::kPaperBody:
      return observe_body(k, c_w, w, alpha, e);
    case SlopeObservationModel::kTorqueFree: {
      const SlopeObservationT<T> wheel = observe_wheel(k, c_w, w, alpha, e);
      const SlopeObservationT<T> body = observe_body(k, c_w, w, alpha, e);
      return {wheel.h - body.h, wheel.dh_dalpha - body.dh_dalpha};
    }
    case SlopeObservationModel::kWheelTorque:
    default:
      return observe_wheel(k, c_w, w, alpha, e);
  }
}

template <typename T>
SlopeObservationT<T> observe(SlopeObservationModel model, const InertiaTermsT<T>& k, T c_w,
                             const SlopeWindowT<T>& w, T alpha) {
  return observe(model, k, c_w, w, alpha, end_angles(w, alpha));
}

// The generalised momentum M of a model at one sample, such that the model's impulse form is
// h = (M_end - M_start) / T + (window means): eq (2)'s wheel momentum
// m12 cos(th_b + a) dth_b + m22 dth_w; minus eq (1)'s body momentum m11 dth_b
// + m12 cos(th_b + a) dth_w for eq (24); their sum for kTorqueFree. The EKF carries it as a
// state, so the rate noise of a sample enters once, not once in each of the two windows
// sharing it.
template <typename T>
struct SlopeMomentumT {
  T m;          // kg m^2/s
  T dm_dalpha;  // kg m^2/s/rad
};

// At one sample with c = cos(th_b + a), s = sin(th_b + a).
template <typename T>
SlopeMomentumT<T> momentum_at(SlopeObservationModel model, const InertiaTermsT<T>& k, T c, T s, T dtheta_b,
                              T dtheta_w) {
  const SlopeMomentumT<T> wheel{k.m12 * c * dtheta_b + k.m22 * dtheta_w, -k.m12 * s * dtheta_b};
  const SlopeMomentumT<T> body{k.m11 * dtheta_b + k.m12 * c * dtheta_w, -k.m12 * s * dtheta_w};
  switch (model) {
    case SlopeObservationModel::kPaperBody:
      return {-body.m, -body.dm_dalpha};
    case SlopeObservationModel::kTorqueFree:
      return {wheel.m + body.m, wheel.dm_dalpha + body.dm_dalpha};
    case SlopeObservationModel::kWheelTorque:
    default:
      return wheel;
  }
}

template <typename T>
SlopeMomentumT<T> momentum(SlopeObservationModel model, const InertiaTermsT<T>& k, T theta_b,
                           T dtheta_b, T dtheta_w, T a) {
  using std::cos;
  using std::sin;
  return momentum_at(model, k, cos(theta_b + a), sin(theta_b + a), dtheta_b, dtheta_w);
}

}  // namespace twip
