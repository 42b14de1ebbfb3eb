#pragma once
// The space mesh: a conforming triangulation of the domain with tagged edges
// and vertices. Triangles are counter-clockwise. Crack edges (perforations and,
// later, nucleated cracks) are ordinary interior edges shared by two
// triangles: the discontinuous Galerkin fields are discontinuous across every
// edge anyway, so a crack needs no duplicated vertices, only its own Riemann
// targets (paper §2.1).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace sdgfrac::mesh {

using Point = Eigen::Vector2d;

enum class EdgeTag : std::int32_t {
  interior = 0,
  outer_boundary = 1,  ///< the 2 m x 2 m square's sides
  wellbore_wall = 2,   ///< the hole's wall, loaded by p(t)
  perforation = 3,     ///< pre-existing crack from the wall, faces loaded by p(t)
};

/// Vertex tags are bit flags: a vertex where a perforation meets the wall has both.
enum VertexTag : std::uint32_t {
  vertex_interior = 0,
  vertex_outer_boundary = 1u << 0,
  vertex_wellbore_wall = 1u << 1,
  vertex_perforation = 1u << 2,
  vertex_perforation_tip = 1u << 3,
};

struct Edge {
  std::array<int, 2> vertices;   ///< ordered so that `triangles[0]` is on the left of v0 -> v1
  std::array<int, 2> triangles;  ///< left and right triangle; right is -1 on the domain boundary
  EdgeTag tag = EdgeTag::interior;
  int perforation = -1;  ///< perforation index (0..count-1) for perforation edges
};

struct Mesh {
  std::vector<Point> vertices;
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise vertex triples
  std::vector<Edge> edges;
  std::vector<std::array<int, 3>> triangle_edges;  ///< triangle_edges[t][i]: edge opposite vertex i of t
  std::vector<std::uint32_t> vertex_tags;          ///< VertexTag bit flags per vertex
  std::vector<double> patch_area;                  ///< area attributed to each vertex (sums to the meshed area)
  std::vector<int> perforation_tips;               ///< tip vertex of each perforation
  std::vector<int> perforation_roots;              ///< vertex where each perforation meets the wall

  // Vertex adjacency in compressed rows: the triangles and the neighbour
  // vertices of vertex v are [offset[v], offset[v+1]) of the arrays.
  std::vector<int> vertex_triangle_offset, vertex_triangles;
  std::vector<int> vertex_neighbour_offset, vertex_neighbours;
  std::vector<int> vertex_edge_offset, vertex_edges;  ///< edges incident to each vertex

  std::size_t vertex_count() const { return vertices.size(); }
  std::size_t triangle_count() const { return triangles.size(); }
  std::size_t edge_count() const { return edges.size(); }
};

/// Signed area of triangle t (positive for counter-clockwise).
double triangle_area(const Mesh& mesh, int t);

/// Smallest interior angle of triangle t, in radians.
double triangle_min_angle(const Mesh& mesh, int t);

/// Builds edges, triangle_edges, adjacency and patch areas from vertices and
/// triangles. Edges listed in `tagged` (vertex pairs, either order) get the
/// given tag and perforation index; edges with one triangle and no tag are
/// outer boundary. Throws std::invalid_argument if the triangulation is not
/// conforming (an edge with more than two triangles) or a triangle is not
/// counter-clockwise.
struct TaggedEdge {
  int a, b;
  EdgeTag tag;
  int perforation = -1;
};
void build_topology(Mesh& mesh, const std::vector<TaggedEdge>& tagged);

/// Patch area of each vertex: one third of the area of every triangle around
/// it (the area the Weibull model (12) attributes to the vertex).
std::vector<double> vertex_patch_areas(const Mesh& mesh);

/// A structured mesh of the rectangle [x0, x0 + width] x [y0, y0 + height]:
/// nx x ny cells, each split into two triangles along alternating diagonals
/// (a "criss-cross"-free, union-jack-free pattern that keeps every triangle
/// right-angled). All boundary edges are tagged outer_boundary. For
/// verification problems (plane waves on a square without a hole).
Mesh structured_rectangle(double x0, double y0, double width, double height, int nx, int ny);

}  // namespace sdgfrac::mesh
