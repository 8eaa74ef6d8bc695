#pragma once
// A payload on the body: a point mass m_p fixed on the body axis at height h above the axle,
// folded into the body's m_b, l_c and I_b (I_b is about the body's centre of mass):
//   m_b' = m_b + m_p
//   l_c' = (m_b l_c + m_p h) / m_b'
//   I_b' = I_b + m_b (l_c - l_c')^2 + m_p (h - l_c')^2     (parallel-axis theorem)
// so m11 = I_b' + m_b' l_c'^2 equals the old body's I_b + m_b l_c^2 plus m_p h^2 about the axle.

#include "sim_host/plant/plant_config.hpp"

namespace twip::sim {

inline PlantRobotParams with_payload(PlantRobotParams robot, double mass_kg, double height_m) {
  if (mass_kg == 0.0) return robot;
  const double m = robot.m_b + mass_kg;
  const double l = (robot.m_b * robot.l_c + mass_kg * height_m) / m;
  robot.I_b += robot.m_b * (robot.l_c - l) * (robot.l_c - l) + mass_kg * (height_m - l) * (height_m - l);
  robot.m_b = m;
  robot.l_c = l;
  return robot;
}

}  // namespace twip::sim
