// Nucleation and propagation after a tent (Fig. 2).
#include "sdgfrac/fracture/crack_growth.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sdgfrac::fracture {

std::optional<Eigen::Vector2d> growth_direction(const CrackSet& cracks, int vertex) {
  const mesh::Mesh& m = cracks.mesh();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (int e : cracks.crack_edges_at(vertex)) {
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

CrackGrowth::CrackGrowth(CrackInterface& cracks, GrowthOptions options)
    : cracks_(&cracks),
      options_(options),
      made_at_(cracks.mesh().edge_count(), std::numeric_limits<double>::infinity()),
      arrival_(cracks.mesh().vertex_count()) {
  if (!(options_.max_tip_speed > 0))
    throw std::invalid_argument("CrackGrowth: max_tip_speed must be positive (infinity: no limit)");
  for (int e : cracks.crack_set().crack_edges()) made_at_[static_cast<std::size_t>(e)] = cracks.crack_set().created(e);
  // Perforations (and any crack present at the start) reached their vertices at their creation.
  for (std::size_t v = 0; v < arrival_.size(); ++v) arrival_[v] = arrival_from_edges(static_cast<int>(v));
}

void CrackGrowth::restore(const std::vector<std::pair<int, double>>& made_at,
                          const std::vector<std::pair<int, CrackArrival>>& arrivals, std::vector<GrowthEvent> events,
                          std::int64_t deferred) {
  for (const auto& [e, t] : made_at) made_at_.at(static_cast<std::size_t>(e)) = t;
  for (std::size_t v = 0; v < arrival_.size(); ++v) arrival_[v] = arrival_from_edges(static_cast<int>(v));
  for (const auto& [v, a] : arrivals) arrival_.at(static_cast<std::size_t>(v)) = a;
  const std::lock_guard<std::mutex> lock(mutex_);
  events_ = std::move(events);
  deferred_.store(deferred);
}

double CrackGrowth::made_at(int edge) const {
  const double t = made_at_[static_cast<std::size_t>(edge)];
  return std::isfinite(t) ? t : set().created(edge);  // a crack added by someone else
}

CrackArrival CrackGrowth::arrival_from_edges(int vertex) const {
  const mesh::Mesh& m = cracks_->mesh();
  const std::vector<int> edges = set().crack_edges_at(vertex);
  CrackArrival a;
  for (int e : edges) a.time = std::min(a.time, made_at(e));
  if (!std::isfinite(a.time)) return a;
  // Forward: the way the crack came, from the far ends of the edges that
  // brought it (made first) to V. Later edges out of V do not change it.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (int e : edges) {
    if (made_at(e) != a.time) continue;
    const auto& v = m.edges[e].vertices;
    sum += (m.vertices[vertex] - m.vertices[v[0] == vertex ? v[1] : v[0]]).normalized();
    ++count;
  }
  // A crack that came through V both ways (a perforation's interior): any way off it is forward.
  if (sum.norm() >= 1e-9 * count) a.forward = sum.normalized();
  return a;
}

double CrackGrowth::arrival_seen_from(int vertex, int w) const {
  // W's record from its last tent, and the crack edges W -> X of the triangles
  // (V, W, X) of V's star: only tents at W or X (V's neighbours, never
  // concurrent with V's tent) change those.
  const mesh::Mesh& m = cracks_->mesh();
  double t = arrival_[static_cast<std::size_t>(w)].time;
  for (int k = m.vertex_triangle_offset[vertex]; k < m.vertex_triangle_offset[vertex + 1]; ++k) {
    const auto& tri = m.triangles[m.vertex_triangles[k]];
    if (tri[0] != w && tri[1] != w && tri[2] != w) continue;
    int x = -1;
    for (int i = 0; i < 3; ++i)
      if (tri[i] != w && tri[i] != vertex) x = tri[i];
    for (int j = m.vertex_edge_offset[w]; j < m.vertex_edge_offset[w + 1]; ++j) {
      const int e = m.vertex_edges[j];
      const auto& ev = m.edges[e].vertices;
      if ((ev[0] == x || ev[1] == x) && set().is_crack(e)) t = std::min(t, made_at(e));
    }
  }
  return t;
}

std::optional<CrackGrowth::RequestPlan> CrackGrowth::plan_request(int vertex, const EffectiveStressMaximum& r,
                                                                  const CrackArrival& here) const {
  const mesh::Mesh& m = cracks_->mesh();
  const bool on_crack = std::isfinite(here.time);
  const auto& away = here.forward;
  // Already served by a crack edge of V running this way?
  for (int e : set().crack_edges_at(vertex)) {  // with the edges made for the requests before
    const auto& v = m.edges[e].vertices;
    const Eigen::Vector2d d = m.vertices[v[0] == vertex ? v[1] : v[0]] - m.vertices[vertex];
    if (away && d.dot(*away) <= 0) continue;  // the crack V came along does not serve a forward request
    if (line_misalignment(std::atan2(d.y(), d.x()), r.crack_angle) <= options_.satisfied_angle) return std::nullopt;
  }
  std::vector<bool> excluded(m.edge_count(), false);
  for (int k = m.vertex_edge_offset[vertex]; k < m.vertex_edge_offset[vertex + 1]; ++k)
    excluded[m.vertex_edges[k]] = set().is_crack(m.vertex_edges[k]);
  const auto choice = best_aligned_edge(m, vertex, r.crack_angle, excluded, away);
  if (!choice || choice->misalignment > options_.max_misalignment) return std::nullopt;
  const int far = choice->far_vertex;
  RequestPlan plan{*choice, -1, 0.0};
  // Which crack vertex this edge extends, and since when the crack is there.
  if (on_crack) {
    plan.from = vertex, plan.t_from = here.time;
  } else if (const double t_far = arrival_seen_from(vertex, far); std::isfinite(t_far)) {
    // A nucleus at V joining the crack at W = far: the crack advancing W -> V.
    // It may not run backwards from W either (W's forward direction).
    const auto& w_forward = arrival_[static_cast<std::size_t>(far)].forward;
    if (w_forward && (m.vertices[vertex] - m.vertices[far]).dot(*w_forward) <= 0) return std::nullopt;
    plan.from = far, plan.t_from = t_far;
  }
  return plan;
}

std::vector<EffectiveStressMaximum> CrackGrowth::requests_at(int vertex, const Eigen::Matrix2d& stress) const {
  if (!options_.requests_on_outer_boundary &&
      (cracks_->mesh().vertex_tags[static_cast<std::size_t>(vertex)] & mesh::vertex_outer_boundary))
    return {};
  const double strength = cracks_->state().vertex_strength()[vertex];
  return crack_requests(stress, shear_criterion(cracks_->state().model()), strength, options_.samples);
}

bool CrackGrowth::would_grow(int vertex, const Eigen::Matrix2d& stress) const {
  const auto requests = requests_at(vertex, stress);
  if (requests.empty()) return false;
  const CrackArrival here = arrival_from_edges(vertex);
  return std::any_of(requests.begin(), requests.end(),
                     [&](const EffectiveStressMaximum& r) { return plan_request(vertex, r, here).has_value(); });
}

std::vector<GrowthEvent> CrackGrowth::check_vertex(int vertex, double t_top, const Eigen::Matrix2d& stress,
                                                   const FrontTime& front_time, std::int64_t tent) {
  std::vector<GrowthEvent> made;
  const mesh::Mesh& m = cracks_->mesh();
  // V's record: edges made at V by its neighbours since its last tent are in now.
  arrival_[static_cast<std::size_t>(vertex)] = arrival_from_edges(vertex);
  const auto requests = requests_at(vertex, stress);
  if (requests.empty()) return made;
  const CrackArrival here = arrival_[static_cast<std::size_t>(vertex)];
  for (const auto& r : requests) {
    const auto plan = plan_request(vertex, r, here);
    if (!plan) continue;
    const EdgeChoice& choice = plan->choice;
    const double length = (m.vertices[choice.far_vertex] - m.vertices[vertex]).norm();
    if (plan->from >= 0 &&
        t_top < plan->t_from + length / options_.max_tip_speed) {  // the tip cannot be at the far end yet
      deferred_.fetch_add(1, std::memory_order_relaxed);
      continue;
    }
    const auto& ev = m.edges[choice.edge].vertices;
    const double t0 = ev[0] == vertex ? t_top : front_time(ev[0]);
    const double t1 = ev[1] == vertex ? t_top : front_time(ev[1]);
    cracks_->add_crack(choice.edge, t0, t1);
    made_at_[static_cast<std::size_t>(choice.edge)] = t_top;
    GrowthEvent event;
    event.vertex = vertex;
    event.edge = choice.edge;
    event.time = t_top;
    event.crack_angle = r.crack_angle;
    event.misalignment = choice.misalignment;
    event.effective_stress = r.effective_stress;
    event.at_tip = std::isfinite(here.time);
    event.from_vertex = plan->from;
    event.tent = tent;
    made.push_back(event);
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
  return check_vertex(tent.vertex, tent.t_top, sigma, front_time, tent.id);
}

std::vector<GrowthEvent> CrackGrowth::events() const {
  std::vector<GrowthEvent> sorted;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    sorted = events_;
  }
  // An edge is made once, so (time, edge) is a total order.
  std::sort(sorted.begin(), sorted.end(), [](const GrowthEvent& a, const GrowthEvent& b) {
    return a.time != b.time ? a.time < b.time : a.edge < b.edge;
  });
  return sorted;
}

double rayleigh_speed_ratio(double nu) {
  if (!(nu > -1 && nu < 0.5)) throw std::invalid_argument("rayleigh_speed_ratio: Poisson ratio must be in (-1, 0.5)");
  // Squared, the Rayleigh equation is y (y^3 - 8 y^2 + (24 - 16 k^2) y - 16 (1 - k^2)) = 0, y = x^2.
  // The cubic is -16 (1 - k^2) < 0 at y = 0 and 1 at y = 1, and its root in (0, 1) solves the
  // unsquared equation (whose two sides are then both positive).
  const double k2 = (1 - 2 * nu) / (2 * (1 - nu));
  auto cubic = [k2](double y) { return ((y - 8) * y + (24 - 16 * k2)) * y - 16 * (1 - k2); };
  double lo = 0, hi = 1;
  for (int i = 0; i < 100 && hi - lo > 1e-16; ++i) {
    const double mid = 0.5 * (lo + hi);
    (cubic(mid) < 0 ? lo : hi) = mid;
  }
  return std::sqrt(0.5 * (lo + hi));
}

double rayleigh_speed(const sdg::Material& material) {
  return rayleigh_speed_ratio(material.poisson_ratio) * material.shear_speed();
}

}  // namespace sdgfrac::fracture
