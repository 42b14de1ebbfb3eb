#include "sdgfrac/sdg/tent_pitcher.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sdgfrac/common/errors.hpp"

namespace sdgfrac::sdg {

namespace {

std::string to_text(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

/// Position of vertex v in triangle tri (0..2); -1 if absent.
int slot_of(const std::array<int, 3>& tri, int v) {
  for (int i = 0; i < 3; ++i) {
    if (tri[i] == v) return i;
  }
  return -1;
}

}  // namespace

VertexStar vertex_star(const mesh::Mesh& mesh, int v) {
  VertexStar star;
  const int t_begin = mesh.vertex_triangle_offset[v], t_end = mesh.vertex_triangle_offset[v + 1];
  const int count = t_end - t_begin;
  // Each triangle of the star, rotated so that V comes first, is (V, a, b)
  // counter-clockwise: it lies left of V -> a and right of V -> b. The
  // counter-clockwise successor of triangle (V, a, b) is the one whose a is b.
  std::vector<int> tris(mesh.vertex_triangles.begin() + t_begin, mesh.vertex_triangles.begin() + t_end);
  std::vector<int> a(count), b(count), slot(count);
  for (int k = 0; k < count; ++k) {
    const auto& tri = mesh.triangles[tris[k]];
    slot[k] = slot_of(tri, v);
    a[k] = tri[(slot[k] + 1) % 3];
    b[k] = tri[(slot[k] + 2) % 3];
  }
  auto find_with_a = [&](int vertex, const std::vector<bool>& used) {
    for (int k = 0; k < count; ++k) {
      if (!used[k] && a[k] == vertex) return k;
    }
    return -1;
  };
  std::vector<bool> used(count, false);
  int remaining = count;
  int fans = 0;
  while (remaining > 0) {
    // Start a fan at a triangle whose a is nobody's b (a boundary side of the
    // star); if there is none the fan is closed and any start will do.
    int start = -1;
    for (int k = 0; k < count && start < 0; ++k) {
      if (used[k]) continue;
      bool is_successor = false;
      for (int j = 0; j < count; ++j) {
        if (!used[j] && j != k && b[j] == a[k]) is_successor = true;
      }
      if (!is_successor) start = k;
    }
    const bool open = start >= 0;
    if (!open) {
      start = 0;
      while (used[start]) ++start;
    }
    ++fans;
    for (int k = start; k >= 0; k = find_with_a(b[k], used)) {
      used[k] = true;
      --remaining;
      star.triangles.push_back(tris[k]);
      star.vertex_slot.push_back(slot[k]);
      star.neighbours.push_back(a[k]);
      if (find_with_a(b[k], used) < 0 && open) star.neighbours.push_back(b[k]);
    }
    if (open) star.closed = false;
  }
  if (fans > 1) star.closed = false;

  // Edges in neighbour order, and the triangles on both sides of each.
  const int e_begin = mesh.vertex_edge_offset[v], e_end = mesh.vertex_edge_offset[v + 1];
  star.edges.assign(star.neighbours.size(), -1);
  star.edge_triangles.assign(star.neighbours.size(), {-1, -1});
  for (std::size_t n = 0; n < star.neighbours.size(); ++n) {
    for (int i = e_begin; i < e_end; ++i) {
      const mesh::Edge& edge = mesh.edges[mesh.vertex_edges[i]];
      const int other = edge.vertices[0] == v ? edge.vertices[1] : edge.vertices[0];
      if (other != star.neighbours[n]) continue;
      star.edges[n] = mesh.vertex_edges[i];
      // edge.triangles[0] is left of vertices[0] -> vertices[1].
      const int left = edge.vertices[0] == v ? edge.triangles[0] : edge.triangles[1];
      const int right = edge.vertices[0] == v ? edge.triangles[1] : edge.triangles[0];
      auto star_index = [&](int t) {
        if (t < 0) return -1;
        const auto it = std::find(star.triangles.begin(), star.triangles.end(), t);
        return it == star.triangles.end() ? -1 : static_cast<int>(it - star.triangles.begin());
      };
      star.edge_triangles[n] = {star_index(left), star_index(right)};
    }
    if (star.edges[n] < 0) {
      throw std::invalid_argument("vertex_star: no mesh edge between vertices " + std::to_string(v) + " and " +
                                  std::to_string(star.neighbours[n]));
    }
  }
  return star;
}

double pitch_limit(const Front& front, const VertexStar& star, int v, double slope, double progress_factor) {
  double limit = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < star.triangles.size(); ++k) {
    const int triangle = star.triangles[k];
    const int i = star.vertex_slot[k];
    const auto& grad_lambda = front.barycentric_gradients(triangle);
    const std::array<double, 3> t = front.triangle_times(triangle);
    // (C) |grad tau|_K <= s: larger root of the quadratic.
    limit = std::min(limit, causal_time_limit(grad_lambda, t, i, slope));
    // (P) no higher than gamma s h_V above the higher of the other two
    // vertices; h_V = 1 / |grad lambda_V|.
    const double highest_other = std::max(t[(i + 1) % 3], t[(i + 2) % 3]);
    limit = std::min(limit, highest_other + progress_factor * slope / grad_lambda[i].norm());
  }
  return limit;
}

void validate(const PitchOptions& options) {
  const std::string source = "pitch options";
  if (!(options.wave_speed > 0.0) || !std::isfinite(options.wave_speed)) {
    throw InputError(source, "wave_speed", to_text(options.wave_speed), "must be positive and finite");
  }
  if (!(options.safety > 0.0 && options.safety <= 1.0)) {
    throw InputError(source, "safety", to_text(options.safety), "must lie in (0, 1]");
  }
  if (!(options.end_time > 0.0) || !std::isfinite(options.end_time)) {
    throw InputError(source, "end_time", to_text(options.end_time), "must be positive and finite");
  }
  if (!(options.start_time >= 0.0 && options.start_time < options.end_time)) {
    throw InputError(source, "start_time", to_text(options.start_time),
                     "must lie in [0, end_time = " + to_text(options.end_time) + ")");
  }
  double previous = -1.0;
  for (double t : options.flat_times) {
    if (!(t >= options.start_time && t < options.end_time)) {
      throw InputError(source, "flat_times", to_text(t),
                       "must lie in [start_time = " + to_text(options.start_time) +
                           ", end_time = " + to_text(options.end_time) + ")");
    }
    if (!(t > previous)) {
      throw InputError(source, "flat_times", to_text(t), "must be strictly ascending");
    }
    previous = t;
  }
  if (options.threads < 1) {
    throw InputError(source, "threads", std::to_string(options.threads), "must be at least 1");
  }
}

TentPitcher::TentPitcher(const mesh::Mesh& mesh, const PitchOptions& options, double progress_factor)
    : front_(mesh, options.start_time), slope_(0.0), progress_factor_(progress_factor) {
  validate(options);
  if (!(progress_factor > 0.0 && progress_factor < 1.0)) {
    throw InputError("pitch options", "progress_factor", to_text(progress_factor), "must lie in (0, 1)");
  }
  if (mesh.vertex_count() == 0 || mesh.triangle_count() == 0) {
    throw InputError("pitch options", "mesh", "", "has no triangles");
  }
  slope_ = causal_slope(options.wave_speed, options.safety);
  caps_ = options.flat_times;
  flat_time_ = options.start_time;
  caps_.push_back(options.end_time);
  stars_.reserve(mesh.vertex_count());
  std::vector<Entry> entries;
  entries.reserve(mesh.vertex_count());
  for (int v = 0; v < static_cast<int>(mesh.vertex_count()); ++v) {
    stars_.push_back(vertex_star(mesh, v));
    if (stars_.back().triangles.empty()) {
      isolated_.push_back(v);
    } else {
      entries.emplace_back(options.start_time, v);
    }
  }
  queue_ = decltype(queue_)(std::greater<Entry>(), std::move(entries));
}

TentPitcher::Step TentPitcher::next(Tent& tent) {
  if (finished_) return Step::finished;
  // (named copies, not a structured binding: the lambda below captures them, which clang 14 cannot)
  const double t_old = queue_.top().first;
  const int v = queue_.top().second;
  const double cap = caps_[cap_index_];
  if (t_old >= cap) {
    // The lowest vertex is at the cap and no vertex is ever raised above
    // it: the whole front is flat at the cap.
    flat_time_ = cap;
    for (int isolated : isolated_) front_.set_time(isolated, cap);  // no triangle: nothing to solve
    if (++cap_index_ == caps_.size()) finished_ = true;
    return Step::flat_front;
  }
  queue_.pop();
  const VertexStar& star = stars_[v];
  double t_new = std::min(pitch_limit(front_, star, v, slope_, progress_factor_), cap);

  // Round-off: make sure the slope computed the way Front reports it does
  // not exceed s (the root is exact only up to a few ulps).
  auto causal_at = [&](double t) {
    front_.set_time(v, t);
    bool ok = true;
    for (int triangle : star.triangles) ok = ok && front_.slope(triangle) <= slope_;
    front_.set_time(v, t_old);
    return ok;
  };
  for (int attempt = 0; attempt < 60 && !causal_at(t_new); ++attempt) {
    t_new = t_old + (t_new - t_old) * (1.0 - std::min(0.5, std::ldexp(1e-12, attempt)));
  }
  if (!(t_new > t_old)) {
    // Round-off in a near tie (a neighbour a few ulps above V): the argument
    // of tent_pitcher.hpp guarantees that rising to the lowest neighbour is
    // admissible when that neighbour is strictly higher.
    double lowest_neighbour = std::numeric_limits<double>::infinity();
    for (int n : star.neighbours) lowest_neighbour = std::min(lowest_neighbour, front_.time(n));
    if (lowest_neighbour > t_old && lowest_neighbour <= cap && causal_at(lowest_neighbour)) t_new = lowest_neighbour;
  }
  if (!(t_new > t_old) || !causal_at(t_new)) {
    throw std::logic_error("tent pitching: vertex " + std::to_string(v) + " at t = " + to_text(t_old) +
                           " cannot advance (front locked; the front lost its progress invariant)");
  }

  tent.id = tents_++;
  tent.vertex = v;
  tent.t_bottom = t_old;
  tent.t_top = t_new;
  tent.neighbours.assign(star.neighbours.begin(), star.neighbours.end());
  tent.neighbour_times.resize(star.neighbours.size());
  for (std::size_t n = 0; n < star.neighbours.size(); ++n) tent.neighbour_times[n] = front_.time(star.neighbours[n]);
  tent.triangles.assign(star.triangles.begin(), star.triangles.end());
  tent.edges.assign(star.edges.begin(), star.edges.end());

  front_.set_time(v, t_new);
  queue_.emplace(t_new, v);
  return Step::tent;
}

}  // namespace sdgfrac::sdg
