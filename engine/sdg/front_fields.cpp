// Cell, corner and star-averaged vertex fields of a flat front (see front_fields.hpp).
#include "sdgfrac/sdg/front_fields.hpp"

#include "sdgfrac/sdg/simplex_quadrature.hpp"

namespace sdgfrac::sdg {

void PointFields::append(const ElasticMedium& medium, const State& q, double strain_energy, double kinetic_energy) {
  const Eigen::Vector3d eps = medium.compliance(q.head<3>());  // eps = S sigma
  velocity.insert(velocity.end(), {q[3], q[4]});
  strain.insert(strain.end(), {eps[0], eps[1], eps[2]});
  stress.insert(stress.end(), {q[0], q[1], q[2]});
  strain_energy_density.push_back(strain_energy);
  kinetic_energy_density.push_back(kinetic_energy);
}

void PointFields::append(const ElasticMedium& medium, const State& q) {
  append(medium, q, medium.strain_energy_density(q), medium.kinetic_energy_density(q));
}

namespace {

State corner_state(const FrontSolution& front, int t, int i) {
  Eigen::Vector3d lambda = Eigen::Vector3d::Zero();
  lambda[i] = 1.0;
  return front.evaluate(t, lambda);
}

}  // namespace

FrontFields front_fields(const mesh::Mesh& mesh, const FrontSolution& front, const ElasticMedium& medium) {
  FrontFields f;
  const int triangles = static_cast<int>(mesh.triangle_count());
  // Degree 2p: exact for the averages of q and of the quadratic energy densities.
  const SimplexQuadrature rule = triangle_quadrature(2 * front.order());
  std::vector<State> corners;
  corners.reserve(3 * static_cast<std::size_t>(triangles));
  for (int t = 0; t < triangles; ++t) {
    State mean = State::Zero();
    double strain_energy = 0, kinetic_energy = 0;
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      const State s = front.evaluate(t, rule.points[q].head<3>());
      mean += rule.weights[q] * s;
      strain_energy += rule.weights[q] * medium.strain_energy_density(s);
      kinetic_energy += rule.weights[q] * medium.kinetic_energy_density(s);
    }
    f.cell.append(medium, mean, strain_energy, kinetic_energy);
    for (int i = 0; i < 3; ++i) {
      corners.push_back(corner_state(front, t, i));
      f.corner.append(medium, corners.back());
    }
  }
  // Star average weighted by triangle area, as fracture::vertex_stress.
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    State sum = State::Zero();
    double area = 0;
    for (int k = mesh.vertex_triangle_offset[v]; k < mesh.vertex_triangle_offset[v + 1]; ++k) {
      const int t = mesh.vertex_triangles[k];
      const double w = mesh::triangle_area(mesh, t);
      for (int i = 0; i < 3; ++i)
        if (mesh.triangles[t][i] == static_cast<int>(v)) sum += w * corners[3 * static_cast<std::size_t>(t) + i];
      area += w;
    }
    f.vertex.append(medium, area > 0 ? State(sum / area) : State::Zero());
  }
  return f;
}

}  // namespace sdgfrac::sdg
