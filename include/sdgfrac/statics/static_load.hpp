#pragma once
// Traction loads of a static solve (docs/statics.md): a traction t(x, n) on
// the body for each kind of loaded face, n the outward unit normal of the
// face. Empty: traction-free. The wellbore problem's loads:
//   wall and both faces of every perforation under pressure p:  t = -p n
//   outer boundary carrying a stress field's traction:          t = sigma(x) n
// (the absorbing boundary of the dynamic run against the Kirsch state acts,
// for slow loading, as a traction boundary carrying the Kirsch traction).
#include <Eigen/Core>
#include <functional>

#include "sdgfrac/mesh/mesh.hpp"

namespace sdgfrac::statics {

/// Traction acting on the body at x through a face of outward unit normal n [Pa].
using TractionField = std::function<Eigen::Vector2d(const mesh::Point& x, const Eigen::Vector2d& n)>;
/// A stress field (sigma_xx, sigma_yy, sigma_xy) [Pa].
using StressField = std::function<Eigen::Vector3d(const mesh::Point& x)>;

/// t = -p n.
TractionField pressure_traction(double p);
/// t = sigma(x) n.
TractionField traction_of(StressField sigma);

struct StaticLoad {
  TractionField wall;         ///< EdgeTag::wellbore_wall
  TractionField perforation;  ///< both faces of every EdgeTag::perforation edge (a slit)
  TractionField crack;        ///< both faces of any other slit edge
  TractionField outer;        ///< EdgeTag::outer_boundary

  /// Unit pressure (p = 1 Pa) on the wall and on both faces of every
  /// perforation, the outer boundary traction-free: the field that, scaled by
  /// p, is the response to the wellbore pressure.
  static StaticLoad unit_wellbore_pressure();
};

}  // namespace sdgfrac::statics
