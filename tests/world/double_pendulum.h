// A planar double pendulum (two links about +y) shared by the energy test and the MuJoCo
// cross-check, with its energy in joint coordinates.
#pragma once

#include <cmath>

#include "tests/world/scene_builder.h"

namespace sp::world::testing {

struct DoublePendulum {
  double g = 9.81;
  double l1 = 0.5, c1 = 0.25, m1 = 1.0, i1 = 0.02;   // length, COM distance, mass, inertia about y
  double c2 = 0.3, m2 = 0.8, i2 = 0.015;
  double i_other = 0.01;                              // inertia about x and z

  spec::Scene scene(double q1, double q2) const {
    spec::Scene s;
    s.gravity = {0, 0, -g};
    spec::Body b;
    b.name = "dp";
    b.fixed_base = true;
    b.base_pos = {0, 0, 2};
    b.links.push_back(make_link("support", -1, {0, 0, 0}, 1.0, {0, 0, 0}, {1e-3, 1e-3, 1e-3}));
    spec::Link upper = make_link("upper", 0, {0, 0, 0}, m1, {0, 0, -c1}, {i_other, i1, i_other});
    upper.joint = revolute({0, 1, 0}, q1);
    spec::Link lower = make_link("lower", 1, {0, 0, -l1}, m2, {0, 0, -c2}, {i_other, i2, i_other});
    lower.joint = revolute({0, 1, 0}, q2);
    b.links.push_back(upper);
    b.links.push_back(lower);
    s.bodies.push_back(b);
    return s;
  }

  /// Kinetic plus potential energy (zero at the pivot height).
  double energy(double q1, double q2, double w1, double w2) const {
    const double w12 = w1 + w2;
    const double kin = 0.5 * (m1 * c1 * c1 + i1) * w1 * w1 +
                       0.5 * m2 * (l1 * l1 * w1 * w1 + c2 * c2 * w12 * w12 + 2 * l1 * c2 * w1 * w12 * std::cos(q2)) +
                       0.5 * i2 * w12 * w12;
    const double pot = -m1 * g * c1 * std::cos(q1) - m2 * g * (l1 * std::cos(q1) + c2 * std::cos(q1 + q2));
    return kin + pot;
  }
};

}  // namespace sp::world::testing
