#pragma once
// The static state of the unperforated wellbore problem, independent of the
// SDG engine (docs/verification-sdg.md, "Wall stress under a held pressure"):
//
//   sigma(x) = Kirsch(x)  +  p [ Lame(x) + sigma_c(x) ],
//
// Kirsch: the in-situ state with the hole unloaded, exact for the square whose
// outer boundary carries the Kirsch traction (the slow limit of the absorbing
// far field); Lame: the pressurised circle in an infinite plate; sigma_c: the
// square's correction, a P2 static solve (statics/) on its own fine mesh with
// the wall free and the outer boundary carrying minus the Lame traction. The
// correction is about 2 % of p at the wall, so the finite-element error at the
// corners of its wall polygon enters only at that scale (mesh-converged to
// 5e-4 p between h_min = 6 and 3 mm, tests/engine/test_wall_static_limit.cpp).
#include <memory>

#include <Eigen/Core>

#include "sdgfrac/engine/realisation_spec.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"

namespace sdgfrac {

class UnperforatedWellboreStatics {
 public:
  /// Meshes the geometry's square and hole (no perforations) with h_min at the wall.
  UnperforatedWellboreStatics(const mesh::WellboreGeometry& geometry, const Material& material, double h_min = 0.006,
                              double h_max = 0.1);
  ~UnperforatedWellboreStatics();
  /// (sigma_xx, sigma_yy, sigma_xy) at x (|x| >= a) under wall pressure p [Pa].
  Eigen::Vector3d stress(const InSituStress& in_situ, double pressure, const mesh::Point& x) const;

 private:
  struct Solve;
  double radius_;
  std::unique_ptr<Solve> solve_;
};

}  // namespace sdgfrac
