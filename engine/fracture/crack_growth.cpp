// Nucleation and propagation after a tent (Fig. 2).
#include "sdgfrac/fracture/crack_growth.hpp"

#include <cmath>

namespace sdgfrac::fracture {

std::optional<Eigen::Vector2d> growth_direction(const CrackInterface& cracks, int vertex) {
  const mesh::Mesh& m = cracks.mesh();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (int k = m.vertex_edge_offset[vertex]; k < m.vertex_edge_offset[vertex + 1]; ++k) {
    const int e = m.vertex_edges[k];
    if (!cracks.is_crack(e)) continue;
    const auto& v = m.edges[e].vertices;
    const int far = v[0] == vertex ? v[1] : v[0];
    sum += (m.vertices[vertex] - m.vertices[far]).normalized();
    ++count;
  }
  if (count == 0) return std::nullopt;
  // On a straight crack through V the directions cancel: any way off the line is "away".
  if (sum.norm() < 1e-9 * count) return std::nullopt;
  return sum.normalized();
}

CrackGrowth::CrackGrowth(CrackInterface& cracks, GrowthOptions options) : cracks_(&cracks), options_(options) {}

std::vector<GrowthEvent> CrackGrowth::check_vertex(int vertex, double t_top, const Eigen::Matrix2d& stress,
                                                   const FrontTime& front_time) {
  std::vector<GrowthEvent> made;
  const double strength = cracks_->vertex_strength()[vertex];
  const auto requests = crack_requests(stress, cracks_->model().beta_s, strength, options_.samples);
  if (requests.empty()) return made;
  const mesh::Mesh& m = cracks_->mesh();
  const auto away = growth_direction(*cracks_, vertex);
  bool on_crack = false;
  for (int k = m.vertex_edge_offset[vertex]; k < m.vertex_edge_offset[vertex + 1]; ++k)
    on_crack = on_crack || cracks_->is_crack(m.vertex_edges[k]);
  for (const auto& r : requests) {
    // Already served by a crack edge of V running this way?
    bool served = false;
    for (int k = m.vertex_edge_offset[vertex]; k < m.vertex_edge_offset[vertex + 1] && !served; ++k) {
      const int e = m.vertex_edges[k];
      if (!cracks_->is_crack(e)) continue;
      const auto& v = m.edges[e].vertices;
      const Eigen::Vector2d d = m.vertices[v[0] == vertex ? v[1] : v[0]] - m.vertices[vertex];
      if (away && d.dot(*away) <= 0) continue;  // the crack V came along does not serve a forward request
      served = line_misalignment(std::atan2(d.y(), d.x()), r.crack_angle) <= options_.satisfied_angle;
    }
    if (served) continue;
    std::vector<bool> excluded(m.edge_count(), false);
    for (int k = m.vertex_edge_offset[vertex]; k < m.vertex_edge_offset[vertex + 1]; ++k)
      excluded[m.vertex_edges[k]] = cracks_->is_crack(m.vertex_edges[k]);
    const auto choice = best_aligned_edge(m, vertex, r.crack_angle, excluded, away);
    if (!choice || choice->misalignment > options_.max_misalignment) continue;
    const auto& ev = m.edges[choice->edge].vertices;
    const double t0 = ev[0] == vertex ? t_top : front_time(ev[0]);
    const double t1 = ev[1] == vertex ? t_top : front_time(ev[1]);
    cracks_->add_crack(choice->edge, t0, t1);
    made.push_back({vertex, choice->edge, t_top, r.crack_angle, choice->misalignment, r.effective_stress, on_crack});
  }
  if (!made.empty()) {
    std::lock_guard<std::mutex> lock(mutex_);
    events_.insert(events_.end(), made.begin(), made.end());
  }
  return made;
}

Eigen::Matrix2d vertex_stress(const mesh::Mesh& mesh, const sdg::FrontSolution& front, int vertex) {
  Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
  double area = 0;
  for (int k = mesh.vertex_triangle_offset[vertex]; k < mesh.vertex_triangle_offset[vertex + 1]; ++k) {
    const int t = mesh.vertex_triangles[k];
    Eigen::Vector3d corner = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i)
      if (mesh.triangles[t][i] == vertex) corner[i] = 1.0;
    const sdg::State q = front.evaluate(t, corner);
    const double w = mesh::triangle_area(mesh, t);
    Eigen::Matrix2d s;
    s << q[0], q[2], q[2], q[1];
    sum += w * s;
    area += w;
  }
  return area > 0 ? Eigen::Matrix2d(sum / area) : Eigen::Matrix2d::Zero();
}

std::vector<GrowthEvent> CrackGrowth::check_tent(const sdg::Tent& tent, const sdg::FrontSolution& front) {
  const Eigen::Matrix2d sigma = vertex_stress(cracks_->mesh(), front, tent.vertex);
  auto front_time = [&tent](int v) {
    for (std::size_t k = 0; k < tent.neighbours.size(); ++k)
      if (tent.neighbours[k] == v) return tent.neighbour_times[k];
    return tent.t_top;  // V itself
  };
  return check_vertex(tent.vertex, tent.t_top, sigma, front_time);
}

std::vector<GrowthEvent> CrackGrowth::events() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return events_;
}

}  // namespace sdgfrac::fracture
