// Traction loads of the static solve (static_load.hpp).
#include "sdgfrac/statics/static_load.hpp"

namespace sdgfrac::statics {

TractionField pressure_traction(double p) {
  return [p](const mesh::Point&, const Eigen::Vector2d& n) -> Eigen::Vector2d { return -p * n; };
}

TractionField traction_of(StressField sigma) {
  return [sigma = std::move(sigma)](const mesh::Point& x, const Eigen::Vector2d& n) -> Eigen::Vector2d {
    const Eigen::Vector3d s = sigma(x);
    return {s[0] * n.x() + s[2] * n.y(), s[2] * n.x() + s[1] * n.y()};
  };
}

StaticLoad StaticLoad::unit_wellbore_pressure() {
  StaticLoad load;
  load.wall = pressure_traction(1.0);
  load.perforation = pressure_traction(1.0);
  return load;
}

}  // namespace sdgfrac::statics
