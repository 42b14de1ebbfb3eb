// Evaluation of a solved static field (static_elasticity.hpp).
#include <stdexcept>
#include <string>

#include "sdgfrac/statics/static_elasticity.hpp"

namespace sdgfrac::statics {
namespace {

Eigen::Vector3d vertex_barycentric(int i) {
  Eigen::Vector3d L = Eigen::Vector3d::Zero();
  L[i] = 1;
  return L;
}

int local_vertex(const mesh::Mesh& m, int t, int v) {
  for (int i = 0; i < 3; ++i)
    if (m.triangles[t][i] == v) return i;
  throw std::invalid_argument("statics: vertex " + std::to_string(v) + " is not a vertex of triangle " +
                              std::to_string(t));
}

}  // namespace

StaticField::StaticField(std::shared_ptr<const LagrangeSpace> space, std::shared_ptr<const TriangleLocator> locator,
                         const sdg::Material& material, Eigen::VectorXd nodal_displacement, double load_imbalance)
    : space_(std::move(space)),
      locator_(std::move(locator)),
      D_(plane_strain_elasticity(material)),
      u_(std::move(nodal_displacement)),
      load_imbalance_(load_imbalance) {}

Eigen::Vector2d StaticField::displacement(int t, const Eigen::Vector3d& L) const {
  const auto N = space_->shape(L);
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  for (int a = 0; a < space_->local_nodes(); ++a) u += N[a] * u_.segment<2>(2 * space_->node(t, a));
  return u;
}

Eigen::Vector3d StaticField::stress(int t, const Eigen::Vector3d& L) const {
  const auto dN = space_->shape_gradients(t, L);
  Eigen::Vector3d strain = Eigen::Vector3d::Zero();  // (eps_xx, eps_yy, gamma_xy)
  for (int a = 0; a < space_->local_nodes(); ++a) {
    const Eigen::Vector2d ua = u_.segment<2>(2 * space_->node(t, a));
    strain[0] += dN(a, 0) * ua.x();
    strain[1] += dN(a, 1) * ua.y();
    strain[2] += dN(a, 1) * ua.x() + dN(a, 0) * ua.y();
  }
  return D_ * strain;
}

Eigen::Vector3d StaticField::vertex_stress(int v, int t) const {
  return stress(t, vertex_barycentric(local_vertex(space_->mesh(), t, v)));
}

Eigen::Vector3d StaticField::vertex_stress(int v) const { return side_stress(v, -1); }

Eigen::Vector3d StaticField::side_stress(int v, int node) const {
  const mesh::Mesh& m = space_->mesh();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double weight = 0;
  for (int k = m.vertex_triangle_offset[v]; k < m.vertex_triangle_offset[v + 1]; ++k) {
    const int t = m.vertex_triangles[k];
    const int i = local_vertex(m, t, v);
    if (node >= 0 && space_->node(t, i) != node) continue;
    const double area = mesh::triangle_area(m, t);
    sum += area * stress(t, vertex_barycentric(i));
    weight += area;
  }
  if (weight == 0)
    throw std::invalid_argument("statics: node " + std::to_string(node) + " is not a node of vertex " +
                                std::to_string(v));
  return sum / weight;
}

Eigen::Vector2d StaticField::vertex_displacement(int v) const {
  const std::vector<int> nodes = space_->vertex_nodes(v);
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  for (int n : nodes) u += u_.segment<2>(2 * n);
  return u / static_cast<double>(nodes.size());
}

MeshLocation StaticField::located(const mesh::Point& x) const {
  const MeshLocation at = locator_->locate(x);
  if (at.triangle < 0)
    throw std::out_of_range("statics: point (" + std::to_string(x.x()) + ", " + std::to_string(x.y()) +
                            ") is outside the mesh");
  return at;
}

Eigen::Vector3d StaticField::stress_at(const mesh::Point& x) const {
  const MeshLocation at = located(x);
  return stress(at.triangle, at.barycentric);
}

Eigen::Vector2d StaticField::displacement_at(const mesh::Point& x) const {
  const MeshLocation at = located(x);
  return displacement(at.triangle, at.barycentric);
}

}  // namespace sdgfrac::statics
