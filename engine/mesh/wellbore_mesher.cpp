// The wellbore domain meshed with CGAL's constrained Delaunay mesher (Mesh_2),
// graded by target_edge_length() and with a minimum-angle bound.
#include <CGAL/Delaunay_mesher_2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>

#include "graded_criteria.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"

namespace sdgfrac::mesh {

namespace {

using detail::CDT;
using detail::CgalPoint;
using detail::GradedCriteria;

/// An input constraint segment and what it represents.
struct Constraint {
  Point a, b;
  EdgeTag tag;
  int perforation;
};

/// The boundary and perforation segments, subdivided at about h(x).
std::vector<Constraint> input_constraints(const WellboreGeometry& g, const MeshOptions& m, std::vector<Point>& tips,
                                          std::vector<Point>& roots) {
  std::vector<Constraint> out;
  const double half = g.domain_size / 2;
  const Point corner[4] = {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
  for (int s = 0; s < 4; ++s) {
    Point a = corner[s], b = corner[(s + 1) % 4];
    int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / m.h_max)));
    for (int i = 0; i < n; ++i)
      out.push_back({a + (b - a) * (double(i) / n), a + (b - a) * (double(i + 1) / n), EdgeTag::outer_boundary, -1});
  }
  // Wall: a polygon inscribed in the circle, with a vertex at every perforation root.
  int per = std::max(g.perforation_count, 1);
  int n = static_cast<int>(std::ceil(2 * std::numbers::pi * g.wellbore_radius / m.h_min / per)) * per;
  std::vector<Point> wall(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double angle = g.perforation_angle + 2 * std::numbers::pi * i / n;
    wall[static_cast<std::size_t>(i)] = g.wellbore_radius * Point(std::cos(angle), std::sin(angle));
  }
  for (int i = 0; i < n; ++i)
    out.push_back(
        {wall[static_cast<std::size_t>(i)], wall[static_cast<std::size_t>((i + 1) % n)], EdgeTag::wellbore_wall, -1});
  for (int k = 0; k < g.perforation_count; ++k) {
    Point root = wall[static_cast<std::size_t>(k) * static_cast<std::size_t>(n / per)];
    Point tip = (g.wellbore_radius + g.perforation_length) * perforation_direction(g, k);
    roots.push_back(root);
    tips.push_back(tip);
    int pieces = std::max(1, static_cast<int>(std::ceil(g.perforation_length / m.h_min)));
    for (int i = 0; i < pieces; ++i)
      out.push_back({root + (tip - root) * (double(i) / pieces), root + (tip - root) * (double(i + 1) / pieces),
                     EdgeTag::perforation, k});
  }
  return out;
}

/// Which input constraint an output constrained edge (p, q) lies on.
const Constraint* owning_constraint(const std::vector<Constraint>& constraints, const Point& p, const Point& q) {
  const Constraint* best = nullptr;
  double best_distance = 1e300;
  for (const Constraint& c : constraints) {
    Point d = c.b - c.a;
    double len2 = d.squaredNorm();
    auto distance = [&](const Point& x) {
      double s = std::clamp((x - c.a).dot(d) / len2, 0.0, 1.0);
      return (x - (c.a + s * d)).norm();
    };
    double dist = std::max(distance(p), distance(q));
    if (dist < best_distance) {
      best_distance = dist;
      best = &c;
    }
  }
  return best;
}

/// Random Steiner points with density proportional to 1/h(x)^2, outside the
/// hole and away from the constraints (mesh perturbation for mesh-bias studies).
std::vector<Point> perturbation_points(const WellboreGeometry& g, const MeshOptions& m) {
  std::vector<Point> points;
  if (m.perturbation_seed == 0 || m.perturbation_density <= 0) return points;
  std::mt19937_64 stream(m.perturbation_seed);
  auto uniform = [&stream] { return (stream() >> 11) * 0x1.0p-53; };
  const double half = g.domain_size / 2;
  // Expected number: density * integral of 1/h^2 over the domain, by a coarse quadrature.
  double expected = 0;
  const int cells = 200;
  const double cell = g.domain_size / cells;
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j) {
      Point x(-half + (i + 0.5) * cell, -half + (j + 0.5) * cell);
      if (x.norm() < g.wellbore_radius) continue;
      double h = target_edge_length(g, m, x);
      expected += cell * cell / (h * h);
    }
  const std::size_t wanted = static_cast<std::size_t>(m.perturbation_density * expected);
  const double h_min2 = m.h_min * m.h_min;
  while (points.size() < wanted) {
    Point x(-half + g.domain_size * uniform(), -half + g.domain_size * uniform());
    double accept = uniform();
    double h = target_edge_length(g, m, x);
    if (accept > h_min2 / (h * h)) continue;  // rejection: density ~ 1/h^2
    if (x.norm() < g.wellbore_radius + 0.5 * h) continue;
    if (half - std::max(std::abs(x.x()), std::abs(x.y())) < 0.5 * h) continue;
    bool near_perforation = false;
    for (int k = 0; k < g.perforation_count; ++k) {
      Point dir = perforation_direction(g, k);
      double s = std::clamp(x.dot(dir), g.wellbore_radius, g.wellbore_radius + g.perforation_length);
      near_perforation |= (x - s * dir).norm() < 0.5 * h;
    }
    if (!near_perforation) points.push_back(x);
  }
  return points;
}

}  // namespace

void put_wall_vertices_on_circle(Mesh& mesh, double radius) {
  bool moved = false;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    if (!(mesh.vertex_tags[v] & vertex_wellbore_wall)) continue;
    const double r = mesh.vertices[v].norm();
    if (std::abs(r - radius) <= 1e-12 * radius) continue;  // an input vertex, already on the circle
    mesh.vertices[v] *= radius / r;
    moved = true;
  }
  if (!moved) return;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    if (triangle_area(mesh, static_cast<int>(t)) <= 0)
      throw std::logic_error("putting the wall vertices on the circle turned a triangle over");
  mesh.patch_area = vertex_patch_areas(mesh);
}

Mesh make_wellbore_mesh(const WellboreGeometry& geometry, const MeshOptions& options,
                        const std::function<bool()>& keep_going) {
  validate(geometry, options);
  std::vector<Point> tips, roots;
  const std::vector<Constraint> constraints = input_constraints(geometry, options, tips, roots);

  CDT cdt;
  for (const Constraint& c : constraints)
    cdt.insert_constraint(CgalPoint(c.a.x(), c.a.y()), CgalPoint(c.b.x(), c.b.y()));
  for (const Point& x : perturbation_points(geometry, options)) cdt.insert(CgalPoint(x.x(), x.y()));

  const double sine = std::sin(options.min_angle_deg * std::numbers::pi / 180);
  GradedCriteria criteria(sine * sine, geometry, options);
  CGAL::Delaunay_mesher_2<CDT, GradedCriteria> mesher(cdt, criteria);
  const std::list<CgalPoint> seeds{CgalPoint(0, 0)};  // inside the hole: not meshed
  mesher.set_seeds(seeds.begin(), seeds.end(), /*mark=*/false);
  if (!keep_going) {
    mesher.refine_mesh();
  } else {
    // The same refinement, one Steiner point at a time, asking the caller
    // every 256 points (a wall-time limit covers meshing too).
    mesher.init();
    for (long step = 0; mesher.step_by_step_refine_mesh(); ++step)
      if (step % 256 == 0 && !keep_going()) throw MeshingStopped("meshing stopped by the caller");
  }

  Mesh mesh;
  std::map<CDT::Vertex_handle, int> index;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    std::array<int, 3> tri{};
    for (int i = 0; i < 3; ++i) {
      auto v = f->vertex(i);
      auto [it, inserted] = index.try_emplace(v, static_cast<int>(mesh.vertices.size()));
      if (inserted) mesh.vertices.emplace_back(v->point().x(), v->point().y());
      tri[static_cast<std::size_t>(i)] = it->second;
    }
    mesh.triangles.push_back(tri);  // CGAL faces are counter-clockwise
  }

  std::vector<TaggedEdge> tagged;
  for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
    if (!cdt.is_constrained(*e)) continue;
    auto va = e->first->vertex(CDT::cw(e->second)), vb = e->first->vertex(CDT::ccw(e->second));
    auto ia = index.find(va), ib = index.find(vb);
    if (ia == index.end() || ib == index.end()) continue;
    const Constraint* c = owning_constraint(constraints, mesh.vertices[static_cast<std::size_t>(ia->second)],
                                            mesh.vertices[static_cast<std::size_t>(ib->second)]);
    tagged.push_back({ia->second, ib->second, c->tag, c->perforation});
  }
  if (options.split_wall_fans) split_two_triangle_wall_fans(mesh.vertices, mesh.triangles, tagged);
  build_topology(mesh, tagged);
  if (options.wall_on_circle) put_wall_vertices_on_circle(mesh, geometry.wellbore_radius);

  auto find_vertex = [&mesh](const Point& x) {
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
      if ((mesh.vertices[v] - x).norm() < 1e-12) return static_cast<int>(v);
    throw std::logic_error("mesher lost an input vertex");
  };
  for (const Point& tip : tips) {
    int v = find_vertex(tip);
    mesh.perforation_tips.push_back(v);
    mesh.vertex_tags[static_cast<std::size_t>(v)] |= vertex_perforation_tip;
  }
  for (const Point& root : roots) mesh.perforation_roots.push_back(find_vertex(root));
  return mesh;
}

}  // namespace sdgfrac::mesh
