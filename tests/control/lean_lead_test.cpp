#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "firmware/control/lean_lead.hpp"

using twip::LeanLead;

namespace {

LeanLead::Params at_1khz() {
  LeanLead::Params p;
  p.dt_s = 0.001f;
  return p;
}

}  // namespace

TEST_CASE("GIVEN an equilibrium lean rising at 0.1 rad/s (a steepening slope) WHEN the filter has settled THEN the "
          "lead is lead_s times that rate") {
  const LeanLead::Params p = at_1khz();
  LeanLead lead(p);
  float out = 0.0f;
  for (int k = 0; k < 2000; ++k) out = lead.update(0.1f * static_cast<float>(k) * p.dt_s, false);
  CHECK(out == doctest::Approx(p.lead_s * 0.1f).epsilon(0.01));
  // AND falling at 0.1 rad/s it leads the other way
  LeanLead down(p);
  for (int k = 0; k < 2000; ++k) out = down.update(-0.1f * static_cast<float>(k) * p.dt_s, false);
  CHECK(out == doctest::Approx(-p.lead_s * 0.1f).epsilon(0.01));
}

TEST_CASE("GIVEN a corner of the ground (the equilibrium steps by 0.2 rad) THEN the lead never exceeds max_lead_rad "
          "and dies out") {
  const LeanLead::Params p = at_1khz();
  LeanLead lead(p);
  float peak = 0.0f;
  float out = 0.0f;
  for (int k = 0; k < 1000; ++k) {
    out = lead.update(0.2f, false);
    peak = std::fmax(peak, out);
  }
  CHECK(peak == doctest::Approx(p.max_lead_rad));  // unclamped: 0.2 x 3 / e = 0.22 rad
  CHECK(std::fabs(out) < 1e-4f);
}

TEST_CASE("GIVEN the hold (lqr-epe's first 2 s after a release) THEN the lead is 0 and starts from 0 when the hold "
          "ends; a non-finite lean gives 0") {
  const LeanLead::Params p = at_1khz();
  LeanLead lead(p);
  for (int k = 0; k < 100; ++k) CHECK(lead.update(0.3f * static_cast<float>(k) * p.dt_s, true) == 0.0f);
  CHECK(lead.update(0.3f * 0.099f, false) == 0.0f);  // released at the lean it followed: no kick
  CHECK(lead.update(NAN, false) == 0.0f);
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
}
