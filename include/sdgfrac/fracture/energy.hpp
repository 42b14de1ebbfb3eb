#pragma once
// Energy bookkeeping on crack interfaces (for the energy balance of docs/design.md, "Metrics").
//
// Power per unit length that the interface takes from the bulk: P = s* . w,
// with w = v*- - v*+ the rate of the jump delta = u- - u+ (the bulk on side +
// receives s* . v*+, the bulk on side - receives -s* . v*-). With the open-face
// traction S (pressure S = (-p, 0) or 0), split P = (s* - S) . w + S . w:
//   fluid work rate       -S . w = p w^1   (the pressure working on the opening)
//   dissipation rate  (s* - S) . w          (damage + friction), >= 0 for every
// contact mode and D (docs/fracture.md), so W_fluid + W_wall = K + U + dissipated.
#include <Eigen/Core>

#include "sdgfrac/fracture/contact.hpp"

namespace sdgfrac::fracture {

/// Rates per unit length at one instant [W/m^2].
struct InterfacePower {
  double dissipation = 0;  ///< (s* - S) . w
  double fluid_work = 0;   ///< -S . w
};

InterfacePower interface_power(const Eigen::Vector2d& traction, const Eigen::Vector2d& jump_rate,
                               const Eigen::Vector2d& open_traction);

/// The same from the targets of one point (uses macroscopic s*, w and S).
InterfacePower interface_power(const InterfaceTargets& targets);

/// Energy per unit length over an interval of length dt from the powers at
/// its start and end (trapezoidal rule) [J/m^2].
InterfacePower interval_energy(const InterfacePower& start, const InterfacePower& end, double dt);

}  // namespace sdgfrac::fracture
