// The working mesh of an h-adaptive run (adaptive_mesh.hpp): the default
// mesh's triangles in the fine region, CGAL's constrained Delaunay mesh of
// the rest, conforming to the fine region's boundary edges.
#include "sdgfrac/mesh/adaptive_mesh.hpp"

#include <CGAL/Delaunay_mesher_2.h>

#include <algorithm>
#include <cmath>
#include <list>
#include <map>
#include <numbers>
#include <stdexcept>

#include "graded_criteria.hpp"

namespace sdgfrac::mesh {

namespace {

using detail::CDT;
using detail::CgalPoint;
using detail::GradedCriteria;

constexpr std::uint32_t loaded_vertex = vertex_wellbore_wall | vertex_perforation;

/// Default-mesh edges the coarse mesh must conform to: the outer boundary
/// and every edge between a fine and a coarse triangle.
std::vector<char> constraint_edges(const Mesh& def, const std::vector<char>& fine) {
  std::vector<char> constraint(def.edge_count(), 0);
  for (std::size_t e = 0; e < def.edge_count(); ++e) {
    const Edge& edge = def.edges[e];
    if (edge.tag == EdgeTag::outer_boundary) {
      constraint[e] = 1;
    } else if (edge.triangles[1] >= 0) {
      const bool left = fine[static_cast<std::size_t>(edge.triangles[0])] != 0;
      const bool right = fine[static_cast<std::size_t>(edge.triangles[1])] != 0;
      constraint[e] = left != right ? 1 : 0;
    }
  }
  return constraint;
}

/// One point inside each connected component of the fine region (triangles
/// joined across edges): the mesher's seeds of the parts it must not mesh.
std::list<CgalPoint> fine_component_seeds(const Mesh& def, const std::vector<char>& fine) {
  std::list<CgalPoint> seeds;
  std::vector<char> seen(fine.size(), 0);
  std::vector<int> stack;
  for (std::size_t t0 = 0; t0 < fine.size(); ++t0) {
    if (!fine[t0] || seen[t0]) continue;
    const auto& tri = def.triangles[t0];
    const Point c = (def.vertices[static_cast<std::size_t>(tri[0])] + def.vertices[static_cast<std::size_t>(tri[1])] +
                     def.vertices[static_cast<std::size_t>(tri[2])]) /
                    3;
    seeds.emplace_back(c.x(), c.y());
    stack.assign(1, static_cast<int>(t0));
    seen[t0] = 1;
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int e : def.triangle_edges[static_cast<std::size_t>(t)]) {
        const Edge& edge = def.edges[static_cast<std::size_t>(e)];
        const int other = edge.triangles[0] == t ? edge.triangles[1] : edge.triangles[0];
        if (other < 0 || !fine[static_cast<std::size_t>(other)] || seen[static_cast<std::size_t>(other)]) continue;
        seen[static_cast<std::size_t>(other)] = 1;
        stack.push_back(other);
      }
    }
  }
  return seeds;
}

/// The coarse size field: h_def(x), or coarser by `rate` per metre from the
/// nearest boundary vertex of the fine region, at most h_max.
struct CoarseSize {
  const WellboreGeometry* geometry;
  const MeshOptions* options;  // the default mesh's, without a size field
  double rate;
  std::vector<Point> boundary;
  std::vector<double> boundary_h;

  double operator()(const Point& x) const {
    const double h_def = target_edge_length(*geometry, *options, x);
    double h = options->h_max;
    for (std::size_t i = 0; i < boundary.size(); ++i) h = std::min(h, boundary_h[i] + rate * (x - boundary[i]).norm());
    return std::max(h_def, h);
  }
};

/// Points of `candidates` strictly inside segment (a, b), in order from a.
std::vector<int> points_on_segment(const Point& a, const Point& b, const std::vector<Point>& candidates) {
  const Point d = b - a;
  const double len2 = d.squaredNorm();
  std::vector<std::pair<double, int>> on;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Point r = candidates[i] - a;
    const double s = r.dot(d) / len2;
    const double off = std::abs(r.x() * d.y() - r.y() * d.x()) / std::sqrt(len2);
    if (s > 1e-9 && s < 1 - 1e-9 && off < 1e-9 * std::sqrt(len2)) on.emplace_back(s, static_cast<int>(i));
  }
  std::sort(on.begin(), on.end());
  std::vector<int> out;
  for (const auto& [s, i] : on) out.push_back(i);
  return out;
}

}  // namespace

AdaptiveMesh make_adaptive_mesh(const Mesh& def, const std::vector<char>& fine, const WellboreGeometry& geometry,
                                const MeshOptions& default_options, const CoarseningOptions& coarsening) {
  if (fine.size() != def.triangle_count())
    throw std::invalid_argument("make_adaptive_mesh: the fine region has the wrong size");
  if (!(coarsening.rate > 0)) throw std::invalid_argument("make_adaptive_mesh: the coarsening rate must be > 0");
  for (std::size_t t = 0; t < fine.size(); ++t)
    for (int v : def.triangles[t])
      if (!fine[t] && (def.vertex_tags[static_cast<std::size_t>(v)] & loaded_vertex))
        throw std::invalid_argument("make_adaptive_mesh: a triangle at the wall or a perforation is not fine");

  // The constrained triangulation of the fine region's boundary and the outer boundary.
  const std::vector<char> constraint = constraint_edges(def, fine);
  CDT cdt;
  std::vector<CDT::Vertex_handle> handle(def.vertex_count());
  std::map<CDT::Vertex_handle, int> default_of;
  MeshOptions plain = default_options;
  plain.size_field = {};
  CoarseSize size{&geometry, &plain, coarsening.rate, {}, {}};
  auto vertex_handle = [&](int v) {
    CDT::Vertex_handle& h = handle[static_cast<std::size_t>(v)];
    if (h == CDT::Vertex_handle()) {
      const Point& x = def.vertices[static_cast<std::size_t>(v)];
      h = cdt.insert(CgalPoint(x.x(), x.y()));
      default_of.emplace(h, v);
      if (!(def.vertex_tags[static_cast<std::size_t>(v)] & vertex_outer_boundary)) {
        size.boundary.push_back(x);
        size.boundary_h.push_back(target_edge_length(geometry, plain, x));
      }
    }
    return h;
  };
  for (std::size_t e = 0; e < def.edge_count(); ++e)
    if (constraint[e])
      cdt.insert_constraint(vertex_handle(def.edges[e].vertices[0]), vertex_handle(def.edges[e].vertices[1]));

  MeshOptions coarse = plain;
  coarse.size_field = [&size](const Point& x) { return size(x); };
  const double sine = std::sin(default_options.min_angle_deg * std::numbers::pi / 180);
  GradedCriteria criteria(sine * sine, geometry, coarse);
  CGAL::Delaunay_mesher_2<CDT, GradedCriteria> mesher(cdt, criteria);
  const std::list<CgalPoint> seeds = fine_component_seeds(def, fine);
  mesher.set_seeds(seeds.begin(), seeds.end(), /*mark=*/false);
  mesher.refine_mesh();

  AdaptiveMesh out;
  Mesh& w = out.mesh;
  std::vector<int> working_of(def.vertex_count(), -1);  // default vertex -> working vertex
  auto working_vertex = [&](int v) {
    int& id = working_of[static_cast<std::size_t>(v)];
    if (id < 0) {
      id = static_cast<int>(w.vertices.size());
      w.vertices.push_back(def.vertices[static_cast<std::size_t>(v)]);
      out.default_vertex.push_back(v);
    }
    return id;
  };
  // The coarse mesher's own points (Steiner points), for the split fine edges.
  std::vector<CDT::Vertex_handle> steiner;
  std::vector<Point> steiner_point;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    if (!default_of.contains(v)) {
      steiner.push_back(v);
      steiner_point.emplace_back(v->point().x(), v->point().y());
    }
  std::map<CDT::Vertex_handle, int> steiner_id;
  auto steiner_vertex = [&](CDT::Vertex_handle h) {
    auto [it, inserted] = steiner_id.try_emplace(h, static_cast<int>(w.vertices.size()));
    if (inserted) {
      w.vertices.emplace_back(h->point().x(), h->point().y());
      out.default_vertex.push_back(-1);
    }
    return it->second;
  };

  // Fine triangles, in the default mesh's order; a fan where the coarse mesher split a boundary edge.
  for (std::size_t t = 0; t < fine.size(); ++t) {
    if (!fine[t]) continue;
    const auto& tri = def.triangles[t];
    std::array<std::vector<int>, 3> split;  // working vertices inside the edge opposite corner i
    int split_edges = 0;
    for (int i = 0; i < 3; ++i) {
      const int e = def.triangle_edges[t][static_cast<std::size_t>(i)];
      if (!constraint[static_cast<std::size_t>(e)]) continue;
      const int a = tri[static_cast<std::size_t>((i + 1) % 3)], b = tri[static_cast<std::size_t>((i + 2) % 3)];
      if (cdt.is_edge(handle[static_cast<std::size_t>(a)], handle[static_cast<std::size_t>(b)])) continue;
      for (int s : points_on_segment(def.vertices[static_cast<std::size_t>(a)],
                                     def.vertices[static_cast<std::size_t>(b)], steiner_point))
        split[static_cast<std::size_t>(i)].push_back(steiner_vertex(steiner[static_cast<std::size_t>(s)]));
      if (split[static_cast<std::size_t>(i)].empty())
        throw std::logic_error("make_adaptive_mesh: a fine boundary edge is neither kept nor split on its line");
      ++split_edges;
    }
    const std::array<int, 3> corner{working_vertex(tri[0]), working_vertex(tri[1]), working_vertex(tri[2])};
    if (split_edges == 0) {
      w.triangles.push_back(corner);
      out.default_triangle.push_back(static_cast<int>(t));
      continue;
    }
    ++out.split_fine_triangles;
    // The boundary of the triangle, counter-clockwise, with the split points.
    std::vector<int> ring;
    for (int i = 0; i < 3; ++i) {
      ring.push_back(corner[static_cast<std::size_t>(i)]);
      const auto& inside = split[static_cast<std::size_t>((i + 2) % 3)];  // the edge from corner i to corner i + 1
      ring.insert(ring.end(), inside.begin(), inside.end());
    }
    if (split_edges == 1) {
      int apex = 0;  // the corner opposite the split edge: a fan without slivers
      while (split[static_cast<std::size_t>(apex)].empty()) ++apex;
      const auto start = std::find(ring.begin(), ring.end(), corner[static_cast<std::size_t>(apex)]);
      std::rotate(ring.begin(), start, ring.end());
      for (std::size_t k = 1; k + 1 < ring.size(); ++k) w.triangles.push_back({ring[0], ring[k], ring[k + 1]});
      for (std::size_t k = 1; k + 1 < ring.size(); ++k) out.default_triangle.push_back(-1);
    } else {
      // Two or three split edges: a fan around the centroid, a new vertex.
      const int centre = static_cast<int>(w.vertices.size());
      w.vertices.push_back((w.vertices[static_cast<std::size_t>(corner[0])] +
                            w.vertices[static_cast<std::size_t>(corner[1])] +
                            w.vertices[static_cast<std::size_t>(corner[2])]) /
                           3);
      out.default_vertex.push_back(-1);
      for (std::size_t k = 0; k < ring.size(); ++k) {
        w.triangles.push_back({centre, ring[k], ring[(k + 1) % ring.size()]});
        out.default_triangle.push_back(-1);
      }
    }
  }
  // The coarse triangles.
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    std::array<int, 3> tri{};
    for (int i = 0; i < 3; ++i) {
      const CDT::Vertex_handle h = f->vertex(i);
      const auto d = default_of.find(h);
      tri[static_cast<std::size_t>(i)] = d != default_of.end() ? working_vertex(d->second) : steiner_vertex(h);
    }
    w.triangles.push_back(tri);  // CGAL faces are counter-clockwise
    out.default_triangle.push_back(-1);
  }

  // The wall and the perforations keep their tags; the outer boundary is every untagged edge with one triangle.
  std::vector<TaggedEdge> tagged;
  for (const Edge& e : def.edges)
    if (e.tag == EdgeTag::wellbore_wall || e.tag == EdgeTag::perforation)
      tagged.push_back({working_of[static_cast<std::size_t>(e.vertices[0])],
                        working_of[static_cast<std::size_t>(e.vertices[1])], e.tag, e.perforation});
  build_topology(w, tagged);
  for (int tip : def.perforation_tips) {
    const int v = working_of[static_cast<std::size_t>(tip)];
    w.perforation_tips.push_back(v);
    w.vertex_tags[static_cast<std::size_t>(v)] |= vertex_perforation_tip;
  }
  for (int root : def.perforation_roots) w.perforation_roots.push_back(working_of[static_cast<std::size_t>(root)]);

  // Edges between two default vertices that are default edges.
  out.default_edge.assign(w.edge_count(), -1);
  for (std::size_t e = 0; e < w.edge_count(); ++e) {
    const int a = out.default_vertex[static_cast<std::size_t>(w.edges[e].vertices[0])];
    const int b = out.default_vertex[static_cast<std::size_t>(w.edges[e].vertices[1])];
    if (a < 0 || b < 0) continue;
    for (int k = def.vertex_edge_offset[static_cast<std::size_t>(a)];
         k < def.vertex_edge_offset[static_cast<std::size_t>(a) + 1]; ++k) {
      const int de = def.vertex_edges[static_cast<std::size_t>(k)];
      const auto& dv = def.edges[static_cast<std::size_t>(de)].vertices;
      if ((dv[0] == a && dv[1] == b) || (dv[0] == b && dv[1] == a)) out.default_edge[e] = de;
    }
  }
  return out;
}

}  // namespace sdgfrac::mesh
