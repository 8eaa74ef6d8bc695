#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "firmware/control/lean_lead.hpp"

using twip::LeanLead;

namespace {

LeanLead::Params at_1khz() {
  LeanLead::Params p;
  p.dt_s = p.ring.dt_s = 0.001f;
  return p;
}

}  // namespace

TEST_CASE("GIVEN an equilibrium lean rising at 0.1 rad/s (a steepening slope) WHEN the filter has settled THEN the "
          "lead is lead_s times that rate") {
  const LeanLead::Params p = at_1khz();
  LeanLead lead(p);
  float out = 0.0f;
  for (int k = 0; k < 2000; ++k) out = lead.update(0.1f * static_cast<float>(k) * p.dt_s, 0.0f, false);
  CHECK(out == doctest::Approx(p.lead_s * 0.1f).epsilon(0.01));
  // AND falling at 0.1 rad/s it leads the other way
  LeanLead down(p);
  for (int k = 0; k < 2000; ++k) out = down.update(-0.1f * static_cast<float>(k) * p.dt_s, 0.0f, false);
  CHECK(out == doctest::Approx(-p.lead_s * 0.1f).epsilon(0.01));
}

TEST_CASE("GIVEN a corner of the ground (the equilibrium steps by 0.2 rad) THEN the lead never exceeds max_lead_rad "
          "and dies out") {
  const LeanLead::Params p = at_1khz();
  LeanLead lead(p);
  float peak = 0.0f;
  float out = 0.0f;
  for (int k = 0; k < 1000; ++k) {
    out = lead.update(0.2f, 0.0f, false);
    peak = std::fmax(peak, out);
  }
  CHECK(peak == doctest::Approx(p.max_lead_rad));  // unclamped: 0.2 x 3 / e = 0.22 rad
  CHECK(std::fabs(out) < 1e-4f);
}

TEST_CASE("GIVEN the hold (lqr-epe's first 2 s after a release) THEN the lead is 0 and starts from 0 when the hold "
          "ends; a non-finite lean gives 0") {
  const LeanLead::Params p = at_1khz();
  LeanLead lead(p);
  for (int k = 0; k < 100; ++k) CHECK(lead.update(0.3f * static_cast<float>(k) * p.dt_s, 0.0f, true) == 0.0f);
  CHECK(lead.update(0.3f * 0.099f, 0.0f, false) == 0.0f);  // released at the lean it followed: no kick
  CHECK(lead.update(NAN, 0.0f, false) == 0.0f);
}

TEST_CASE("GIVEN the loop ringing (a 2.7 Hz, 0.4 m/s speed error, the lighter body's) WHEN it has rung for the "
          "window THEN the lead is a few percent of itself; a steady speed error leaves it whole") {
  const LeanLead::Params p = at_1khz();
  LeanLead ringing(p);
  LeanLead steady(p);
  float out_ringing = 0.0f, out_steady = 0.0f;
  for (int k = 0; k < 10000; ++k) {
    const float t = static_cast<float>(k) * p.dt_s;
    const float theta = 0.1f * t;  // the equilibrium rising at 0.1 rad/s in both
    out_ringing = ringing.update(theta, 0.4f * std::sin(2.0f * 3.14159265f * 2.7f * t), false);
    out_steady = steady.update(theta, 0.3f, false);
  }
  CHECK(out_steady == doctest::Approx(p.lead_s * 0.1f).epsilon(0.01));
  CHECK(steady.authority() == doctest::Approx(1.0f));
  CHECK(ringing.authority() < 0.05f);
  CHECK(std::fabs(out_ringing) < 0.05f * p.lead_s * 0.1f);
}

TEST_CASE("LeanLead::Params::validate names the bad field") {
  LeanLead::Params p;
  CHECK(p.validate() == nullptr);
  p.lead_s = -0.1f;
  CHECK(std::string(p.validate()) == "lead_s");
  p = LeanLead::Params{};
  p.filter_s = p.dt_s / 2.0f;
  CHECK(std::string(p.validate()) == "filter_s");
  p = LeanLead::Params{};
  p.max_lead_rad = 0.5f;
  CHECK(std::string(p.validate()) == "max_lead_rad");
  p = LeanLead::Params{};
  p.dt_s = 0.0f;
  CHECK(std::string(p.validate()) == "dt_s");
  p = at_1khz();
  p.ring.dt_s = 0.002f;  // not the lead's tick
  CHECK(std::string(p.validate()) == "ring");
  p = at_1khz();
  p.ring.ring_mps = 0.0f;
  CHECK(std::string(p.validate()) == "ring");
}
