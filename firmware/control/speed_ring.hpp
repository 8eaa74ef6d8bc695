#pragma once
// SpeedRing: how hard the speed error rings at the closed loop's own frequencies, and the
// authority a feed-forward that can feed that ringing keeps. lqr-epe's lean lead differentiates
// the equilibrium lean asin(d_hat / n12), and the wheel disturbance observer's d_hat carries the
// model's inertia error times the wheel's acceleration: on a body lighter than the model (plant
// m_b x0.6) that loop rings at 2.6-2.8 Hz, 0.2-0.4 m/s of speed error for as long as the ground
// keeps it excited (on flat ground it decays in ~15 s; RMS speed error 0.12 m/s, 0.018 without
// the lead), where the lead's purpose, a ground whose equilibrium moves, lives below 0.5 Hz.
//
//   band = speed error through a high pass (low_s) and a low pass (high_s): 1-5 Hz
//   ms   = band^2 averaged over window_s (a first-order lag)
//   authority = 1 / (1 + (ms / ring_mps^2)^4)
//
// The fourth power makes it a soft switch: a corner of the ground rings the band for under a
// second (1 s moving RMS up to 0.15-0.27 m/s on paper-piecewise, nominal and +-20 % bodies),
// which the window averages down and the power all but ignores; the sustained 0.26-0.31 m/s of
// the lighter body is cut to a few percent. lqr-epe's RMS position error (m, seed 1, paper-sine /
// paper-piecewise / slope-updown) without the authority, then with ring_mps / window_s / power:
//   nominal      0.0835 / 0.0569 / 0.0419    0.15 / 2 s / 1: 0.0838 / 0.0587 / 0.0425
//   m_b x0.6     0.281 / 0.242 / 0.149                        0.224 / 0.153 / 0.110
//   nominal      (0.12 / 3 s / 4, the defaults)               0.0835 / 0.0572 / 0.0419
//   m_b x0.6                                                  0.235 / 0.145 / 0.111
// (0.10 / 4 s / 4: nominal 0.0835 / 0.0574 / 0.0420, m_b x0.6 0.251 / 0.136 / 0.107).
//
//   SpeedRing ring(SpeedRing::Params{});       // params.validate() == nullptr
//   const float a = ring.update(v_err, hold);  // every tick; hold: the state restarts, a = 1

namespace twip {

class SpeedRing {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float low_s = 0.15f;    // s, the high pass's time constant: the band starts near 1 Hz
    float high_s = 0.03f;   // s, the low pass's: the band ends near 5 Hz
    float window_s = 3.0f;  // s, the mean square's averaging time
    float ring_mps = 0.12f; // m/s, the band's RMS at which the authority is one half
    const char* validate() const;  // nullptr or the bad field
  };

  explicit SpeedRing(const Params& params)
      : k_low_(params.dt_s / params.low_s),
        k_high_(params.dt_s / params.high_s),
        k_window_(params.dt_s / params.window_s),
        inv_ring2_(1.0f / (params.ring_mps * params.ring_mps)) {}
  void reset();
  // The authority for this tick's speed error (m/s). While `hold` the filters restart from
  // the speed error as it is (no ringing yet) and the authority is 1; a non-finite speed error
  // leaves the state as it was and returns the last authority.
  float update(float speed_error_mps, bool hold);
  float rms_mps() const;          // the band's RMS over the window
  float authority() const { return authority_; }

 private:
  // The filters' per-tick factors dt / tau and 1 / ring_mps^2, derived once.
  float k_low_;
  float k_high_;
  float k_window_;
  float inv_ring2_;
  float slow_ = 0.0f;   // m/s, the speed error through the low_s lag (the high pass's complement)
  float band_ = 0.0f;   // m/s, the high-passed error through the high_s lag
  float ms_ = 0.0f;     // m^2/s^2, band^2 averaged
  float authority_ = 1.0f;
};

}  // namespace twip
