// Factory helpers of the boundary conditions (see boundary_conditions.hpp).
#include "sdgfrac/sdg/boundary_conditions.hpp"

#include <utility>

namespace sdgfrac::sdg {

BoundaryCondition BoundaryCondition::pressure(std::function<double(double)> p) {
  BoundaryCondition bc;
  bc.kind = BoundaryKind::traction;
  bc.traction = [p = std::move(p)](const mesh::Point&, double t, const Eigen::Vector2d& n) -> Eigen::Vector2d {
    return -p(t) * n;  // S = -p n on the pressurised face
  };
  return bc;
}

BoundaryCondition BoundaryCondition::absorbing(std::function<State(const mesh::Point&, double)> exterior) {
  BoundaryCondition bc;
  bc.kind = BoundaryKind::absorbing;
  bc.exterior = std::move(exterior);
  return bc;
}

BoundaryCondition BoundaryCondition::traction_of(std::function<State(const mesh::Point&, double)> field) {
  BoundaryCondition bc;
  bc.kind = BoundaryKind::traction;
  bc.traction = [f = std::move(field)](const mesh::Point& x, double t, const Eigen::Vector2d& n) -> Eigen::Vector2d {
    return sdgfrac::sdg::traction(f(x, t), n);
  };
  return bc;
}

}  // namespace sdgfrac::sdg
