#include "sdgfrac/engine/crack_growth.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "sdgfrac/fracture/nucleation.hpp"

namespace sdgfrac {

Eigen::Matrix2d vertex_stress(const mesh::Mesh& mesh, const sdg::FrontSolution& front, const sdg::Tent& tent) {
  Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
  double area = 0;
  for (int t : tent.triangles) {
    const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
    Eigen::Vector3d lambda = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i)
      if (tri[static_cast<std::size_t>(i)] == tent.vertex) lambda[i] = 1.0;
    const sdg::State q = front.evaluate(t, lambda);
    const double a = mesh::triangle_area(mesh, t);
    Eigen::Matrix2d s;
    s << q[0], q[2], q[2], q[1];
    sum += a * s;
    area += a;
  }
  return sum / area;
}

CrackGrowth::CrackGrowth(const mesh::Mesh& mesh, fracture::CrackInterface& cracks, double beta_s,
                         double max_misalignment)
    : mesh_(mesh),
      cracks_(cracks),
      beta_s_(beta_s),
      max_misalignment_(max_misalignment),
      misalignment_(mesh.edge_count(), std::numeric_limits<double>::quiet_NaN()) {}

void CrackGrowth::after_tent(const sdg::Tent& tent, const sdg::FrontSolution& front) {
  const int v = tent.vertex;
  if (mesh_.vertex_tags[static_cast<std::size_t>(v)] & mesh::vertex_outer_boundary) return;

  // Crack edges at V: none (nucleation), one (a tip), more (inside a crack).
  int crack_edges = 0;
  std::optional<Eigen::Vector2d> forward;
  for (int e : tent.edges)
    if (cracks_.is_crack(e)) {
      ++crack_edges;
      const auto& ev = mesh_.edges[static_cast<std::size_t>(e)].vertices;
      const int other = ev[0] == v ? ev[1] : ev[0];
      forward = (mesh_.vertices[static_cast<std::size_t>(v)] - mesh_.vertices[static_cast<std::size_t>(other)]).normalized();
    }
  if (crack_edges >= 2) return;
  if (crack_edges == 0) forward.reset();

  const double strength = cracks_.vertex_strength()[static_cast<std::size_t>(v)];
  const Eigen::Matrix2d stress = vertex_stress(mesh_, front, tent);
  const auto requests = fracture::crack_requests(stress, beta_s_, strength);
  if (requests.empty()) return;

  const mesh::Point& x = mesh_.vertices[static_cast<std::size_t>(v)];
  for (const fracture::EffectiveStressMaximum& request : requests) {
    // The edge of V best aligned with the requested line (cracked or not).
    int best = -1;
    double best_angle = 1e9;
    for (int e : tent.edges) {
      const mesh::Edge& edge = mesh_.edges[static_cast<std::size_t>(e)];
      if (edge.triangles[1] < 0) continue;  // boundary edges cannot open
      const int other = edge.vertices[0] == v ? edge.vertices[1] : edge.vertices[0];
      const Eigen::Vector2d d = mesh_.vertices[static_cast<std::size_t>(other)] - x;
      if (forward && d.dot(*forward) <= 0) continue;
      const double angle = fracture::line_misalignment(std::atan2(d.y(), d.x()), request.crack_angle);
      if (angle < best_angle) {
        best_angle = angle;
        best = e;
      }
    }
    if (best < 0 || cracks_.is_crack(best) || best_angle > max_misalignment_) continue;
    const auto& ev = mesh_.edges[static_cast<std::size_t>(best)].vertices;
    auto time_of = [&](int vertex) {
      if (vertex == v) return tent.t_top;
      for (std::size_t k = 0; k < tent.neighbours.size(); ++k)
        if (tent.neighbours[k] == vertex) return tent.neighbour_times[k];
      return tent.t_top;
    };
    cracks_.add_crack(best, time_of(ev[0]), time_of(ev[1]));
    misalignment_[static_cast<std::size_t>(best)] = best_angle;
  }
}

}  // namespace sdgfrac
