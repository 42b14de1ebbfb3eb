// Static state of the unperforated wellbore (see static_reference.hpp).
#include "sdgfrac/engine/static_reference.hpp"

#include "sdgfrac/sdg/kirsch.hpp"
#include "sdgfrac/statics/static_elasticity.hpp"

namespace sdgfrac {

struct UnperforatedWellboreStatics::Solve {
  mesh::Mesh mesh;
  std::unique_ptr<statics::StaticProblem> problem;
  std::unique_ptr<statics::StaticField> correction;
};

UnperforatedWellboreStatics::UnperforatedWellboreStatics(const mesh::WellboreGeometry& geometry,
                                                         const Material& material, double h_min, double h_max)
    : radius_(geometry.wellbore_radius), solve_(std::make_unique<Solve>()) {
  mesh::WellboreGeometry g = geometry;
  g.perforation_count = 0;
  mesh::MeshOptions o;
  o.h_min = h_min;
  o.h_max = h_max;
  solve_->mesh = mesh::make_wellbore_mesh(g, o);
  solve_->problem = std::make_unique<statics::StaticProblem>(solve_->mesh, material, 2);
  statics::StaticLoad load;  // wall free; outer boundary: minus the unit Lame traction
  const double a = radius_;
  load.outer = statics::traction_of(
      [a](const mesh::Point& x) -> Eigen::Vector3d { return -sdg::lame_pressure_state(1.0, a, x).head<3>(); });
  solve_->correction = std::make_unique<statics::StaticField>(solve_->problem->solve(load));
}

UnperforatedWellboreStatics::~UnperforatedWellboreStatics() = default;

Eigen::Vector3d UnperforatedWellboreStatics::stress(const InSituStress& in_situ, double pressure,
                                                    const mesh::Point& x) const {
  const Eigen::Vector3d unit = sdg::lame_pressure_state(1.0, radius_, x).head<3>() + solve_->correction->stress_at(x);
  return sdg::kirsch_state(in_situ, radius_, x).head<3>() + pressure * unit;
}

}  // namespace sdgfrac
