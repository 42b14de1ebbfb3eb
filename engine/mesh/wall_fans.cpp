// Two-triangle wall fans split (see wellbore_mesh.hpp, split_two_triangle_wall_fans).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "sdgfrac/mesh/wellbore_mesh.hpp"

namespace sdgfrac::mesh {
namespace {

bool tagged_edge(const std::vector<TaggedEdge>& tagged, int a, int b) {
  return std::any_of(tagged.begin(), tagged.end(),
                     [&](const TaggedEdge& e) { return (e.a == a && e.b == b) || (e.a == b && e.b == a); });
}

double smallest_angle(const std::vector<Point>& vertices, const std::array<int, 3>& tri) {
  double worst = 4;
  for (int i = 0; i < 3; ++i) {
    const Point& p = vertices[static_cast<std::size_t>(tri[static_cast<std::size_t>(i)])];
    const Point d1 = vertices[static_cast<std::size_t>(tri[static_cast<std::size_t>((i + 1) % 3)])] - p;
    const Point d2 = vertices[static_cast<std::size_t>(tri[static_cast<std::size_t>((i + 2) % 3)])] - p;
    worst = std::min(worst, std::atan2(std::abs(d1.x() * d2.y() - d1.y() * d2.x()), d1.dot(d2)));
  }
  return worst;
}

bool has(const std::array<int, 3>& t, int v) { return t[0] == v || t[1] == v || t[2] == v; }

std::array<int, 3> replaced(std::array<int, 3> t, int from, int to) {
  for (int& v : t)
    if (v == from) v = to;
  return t;
}

/// Splits edge (w, b) of triangle `k` at its midpoint, with the triangle across it;
/// false when (w, b) is tagged or on the boundary.
bool split_edge_of(std::vector<Point>& vertices, std::vector<std::array<int, 3>>& triangles,
                   const std::vector<TaggedEdge>& tagged, std::size_t k, int w, int b) {
  if (tagged_edge(tagged, w, b)) return false;
  std::size_t across = triangles.size();
  for (std::size_t j = 0; j < triangles.size(); ++j)
    if (j != k && has(triangles[j], w) && has(triangles[j], b)) across = j;
  if (across == triangles.size()) return false;
  const int m = static_cast<int>(vertices.size());
  vertices.push_back(0.5 * (vertices[static_cast<std::size_t>(w)] + vertices[static_cast<std::size_t>(b)]));
  std::array<std::size_t, 4> star{};
  int n = 0;
  for (std::size_t t : {k, across}) {
    const std::array<int, 3> old = triangles[t];
    triangles[t] = replaced(old, w, m);  // same orientation: m lies on the edge (w, b)
    triangles.push_back(replaced(old, b, m));
    star[static_cast<std::size_t>(n++)] = t;
    star[static_cast<std::size_t>(n++)] = triangles.size() - 1;
  }
  // Smooth m: the centroid of its four neighbours when that keeps its star
  // counter-clockwise and raises the star's smallest angle (halving the
  // triangles at the edge halves their angles at v and at the far vertex).
  auto smallest_angle_of_star = [&] {
    double worst = 4;
    for (std::size_t t : star) {
      const auto& tri = triangles[t];
      const Point e1 = vertices[static_cast<std::size_t>(tri[1])] - vertices[static_cast<std::size_t>(tri[0])];
      const Point e2 = vertices[static_cast<std::size_t>(tri[2])] - vertices[static_cast<std::size_t>(tri[0])];
      if (e1.x() * e2.y() - e1.y() * e2.x() <= 0) return -1.0;  // turned over
      worst = std::min(worst, smallest_angle(vertices, tri));
    }
    return worst;
  };
  const Point midpoint = vertices.back();
  Point centroid = Point::Zero();
  std::set<int> neighbours;
  for (std::size_t t : star)
    for (int u : triangles[t])
      if (u != m) neighbours.insert(u);
  for (int u : neighbours) centroid += vertices[static_cast<std::size_t>(u)];
  centroid /= static_cast<double>(neighbours.size());
  const double before = smallest_angle_of_star();
  vertices.back() = centroid;
  if (!(smallest_angle_of_star() > before)) vertices.back() = midpoint;
  return true;
}

}  // namespace

int split_two_triangle_wall_fans(std::vector<Point>& vertices, std::vector<std::array<int, 3>>& triangles,
                                 const std::vector<TaggedEdge>& tagged) {
  std::set<int> wall;
  for (const TaggedEdge& e : tagged)
    if (e.tag == EdgeTag::wellbore_wall) wall.insert({e.a, e.b});
  std::set<int> skipped;  // fans neither of whose far edges can be split
  int splits = 0;
  for (;;) {
    std::map<int, std::vector<std::size_t>> fans;
    for (std::size_t k = 0; k < triangles.size(); ++k)
      for (int v : triangles[k])
        if (wall.count(v)) fans[v].push_back(k);
    int v = -1;
    for (const auto& [vertex, ts] : fans)
      if (ts.size() == 2 && !skipped.count(vertex)) {
        v = vertex;
        break;
      }
    if (v < 0) return splits;
    const std::array<std::size_t, 2> two{fans[v][0], fans[v][1]};
    int w = -1;  // the interior neighbour both triangles share
    for (int u : triangles[two[0]])
      if (u != v && has(triangles[two[1]], u)) w = u;
    // Split on the side that leaves the larger smallest angle.
    bool done = false;
    double best = -1;
    std::vector<Point> best_vertices;
    std::vector<std::array<int, 3>> best_triangles;
    for (std::size_t k : two) {
      int b = -1;  // the triangle's wall neighbour of v
      for (int u : triangles[k])
        if (u != v && u != w) b = u;
      std::vector<Point> vs = vertices;
      std::vector<std::array<int, 3>> ts = triangles;
      if (w < 0 || b < 0 || !split_edge_of(vs, ts, tagged, k, w, b)) continue;
      double worst = 4;
      for (std::size_t t = triangles.size() - 2; t < ts.size(); ++t) worst = std::min(worst, smallest_angle(vs, ts[t]));
      for (std::size_t t : two) worst = std::min(worst, smallest_angle(vs, ts[t]));
      for (std::size_t t = 0; t < triangles.size(); ++t)
        if (ts[t] != triangles[t]) worst = std::min(worst, smallest_angle(vs, ts[t]));
      if (worst > best) {
        best = worst;
        best_vertices = std::move(vs);
        best_triangles = std::move(ts);
        done = true;
      }
    }
    if (done) {
      vertices = std::move(best_vertices);
      triangles = std::move(best_triangles);
    }
    if (done)
      ++splits;
    else
      skipped.insert(v);
  }
}

}  // namespace sdgfrac::mesh
