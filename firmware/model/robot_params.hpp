#pragma once
// Physical parameters of the planar TWIP (DESIGN.md section 4), and the lumped inertia
// and gravity terms of eq (1)-(2). Templated on the scalar: the firmware uses float, the
// plant simulator double, so both read the same defaults.

#include <cmath>

namespace twip {

template <typename T>
struct RobotParamsT {
  T m_w = T(6.62);      // kg, mass of the two wheels together
  T m_b = T(26.293);    // kg, mass of the body
  T I_b = T(3.004);     // kg m^2, body inertia about its centre of mass (m11 = I_b + m_b l_c^2)
  T I_w = T(0.0189);    // kg m^2, inertia of the two wheels about the axle
  T r = T(0.107);       // m, wheel radius
  T l_c = T(0.2953);    // m, axle to body centre of mass
  T g = T(9.8);         // m/s^2, the paper's constants (m11.. n22) need 9.8
  T c_w = T(0.1);       // N m s/rad, viscous damping of wheel-vs-body rotation; the paper
                        // gives no value: 0.1 costs 0.28 Nm at 0.3 m/s, a geared hub's order
  // Yaw (the paper gives neither; sim_host/plant/README.md, "Yaw", justifies both).
  T track_m = T(0.5);   // m, distance between the two wheels' contact points
  T I_bz = T(0.65);     // kg m^2, body inertia about its long (up) axis through the centre
                        // of mass: a 0.42 m wide, 0.35 m deep box of m_b

  // The same robot in another scalar (the plant's double <-> the firmware's float).
  template <typename U>
  RobotParamsT<U> as() const {
    RobotParamsT<U> o;
    o.m_w = static_cast<U>(m_w);
    o.m_b = static_cast<U>(m_b);
    o.I_b = static_cast<U>(I_b);
    o.I_w = static_cast<U>(I_w);
    o.r = static_cast<U>(r);
    o.l_c = static_cast<U>(l_c);
    o.g = static_cast<U>(g);
    o.c_w = static_cast<U>(c_w);
    o.track_m = static_cast<U>(track_m);
    o.I_bz = static_cast<U>(I_bz);
    return o;
  }

  // Returns nullptr when every field is physical, else the name of the first bad field.
  const char* validate() const {
    if (!(m_w > T(0))) return "m_w";
    if (!(m_b > T(0))) return "m_b";
    if (!(I_b > T(0))) return "I_b";
    if (!(I_w >= T(0))) return "I_w";
    if (!(r > T(0))) return "r";
    if (!(l_c > T(0))) return "l_c";
    if (!(g > T(0))) return "g";
    if (!(c_w >= T(0)) || !std::isfinite(c_w)) return "c_w";
    if (!(track_m > T(0)) || !std::isfinite(track_m)) return "track_m";
    if (!(I_bz > T(0)) || !std::isfinite(I_bz)) return "I_bz";
    if (!std::isfinite(m_w + m_b + I_b + I_w + r + l_c + g)) return "non-finite";
    return nullptr;
  }
};

// The lumped coefficients of eq (1)-(2) as the paper names them (Sec II-A).
template <typename T>
struct InertiaTermsT {
  T m11;  // kg m^2, I_b + m_b l_c^2 (body about the axle)
  T m12;  // kg m^2, m_b r l_c (coupling)
  T m22;  // kg m^2, I_w + (m_b + m_w) r^2 (wheel, with the carried mass)
  T n12;  // N m, m_b g l_c (gravity torque on the body; the paper prints it as "n11")
  T n22;  // N m, (m_w + m_b) g r (gravity along the slope)

  static InertiaTermsT from(const RobotParamsT<T>& p) {
    return InertiaTermsT{p.I_b + p.m_b * p.l_c * p.l_c, p.m_b * p.r * p.l_c,
                         p.I_w + (p.m_b + p.m_w) * p.r * p.r, p.m_b * p.g * p.l_c,
                         (p.m_w + p.m_b) * p.g * p.r};
  }
};

// Yaw about the vertical through the axle centre, J(th_b) = j0 + j_pitch sin^2 th_b
// (sim_host/plant/README.md, "Yaw"): the body's I_bz upright, I_b + m_b l_c^2 = m11 when it
// lies flat (its roll inertia taken equal to its pitch inertia I_b), the wheels' masses at
// +-track/2, their spin (track / 2r per rad of yaw) and their diametral inertia I_w / 2.
template <typename T>
struct YawTermsT {
  T k_track;  // track / (2 r): each wheel's rotation per rad of yaw (left -, right +)
  T j0;       // kg m^2, yaw inertia upright
  T j_pitch;  // kg m^2, m11 - I_bz: J grows by this times sin^2 th_b

  static YawTermsT from(const RobotParamsT<T>& p) {
    const T k = p.track_m / (T(2) * p.r);
    const T half_track = T(0.5) * p.track_m;
    return YawTermsT{k,
                     p.I_bz + p.m_w * half_track * half_track + p.I_w * k * k + T(0.5) * p.I_w,
                     p.I_b + p.m_b * p.l_c * p.l_c - p.I_bz};
  }
};

using RobotParams = RobotParamsT<float>;
using InertiaTerms = InertiaTermsT<float>;

}  // namespace twip
