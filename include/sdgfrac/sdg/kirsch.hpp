#pragma once
// Kirsch solution (docs/design.md, "Problem and defaults"): plane-strain static stress around an unloaded,
// traction-free circular hole of radius a at the origin, under far-field
// compression sigma_xx = -sigma_H, sigma_yy = -sigma_h. With
// S1 = -sigma_H, S2 = -sigma_h, P = (S1 + S2)/2, Q = (S1 - S2)/2 and theta
// measured from the x axis:
//   sigma_rr = P (1 - a^2/r^2) + Q (1 - 4 a^2/r^2 + 3 a^4/r^4) cos 2 theta
//   sigma_tt = P (1 + a^2/r^2) - Q (1 + 3 a^4/r^4) cos 2 theta
//   sigma_rt = -Q (1 + 2 a^2/r^2 - 3 a^4/r^4) sin 2 theta
// Plus the static Lame field of a pressure p in the hole (infinite medium):
//   sigma_rr = -p a^2/r^2, sigma_tt = +p a^2/r^2.
#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/elastic_state.hpp"
#include "sdgfrac/sdg/material.hpp"

namespace sdgfrac::sdg {

/// Kirsch state (stress; zero velocity) at x; valid for |x| >= a.
State kirsch_state(const InSituStress& in_situ, double hole_radius, const mesh::Point& x);

/// Lame stress of pressure p in a hole of radius a (zero velocity), at x.
State lame_pressure_state(double pressure, double hole_radius, const mesh::Point& x);

/// Polar components (sigma_rr, sigma_tt, sigma_rt) of a state's stress at x.
Eigen::Vector3d polar_stress(const State& q, const mesh::Point& x);

}  // namespace sdgfrac::sdg
