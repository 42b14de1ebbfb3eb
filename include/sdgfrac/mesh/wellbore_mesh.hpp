#pragma once
// The paper's domain (Fig. 3): a square with a circular wellbore at its centre
// and straight perforations from the wall, meshed with CGAL's constrained
// Delaunay mesher and graded from h_min near the wellbore and perforation tips
// to h_max at the outer boundary.
#include <cstdint>
#include <functional>
#include <stdexcept>

#include "sdgfrac/mesh/mesh.hpp"

namespace sdgfrac::mesh {

struct WellboreGeometry {
  double domain_size = 2.0;         ///< side of the square domain [m]
  double wellbore_radius = 0.1;     ///< [m] (not given by the paper)
  int perforation_count = 4;        ///< at equal phasing (90 deg for 4)
  double perforation_length = 0.1;  ///< from the wall to the tip [m] (not given by the paper)
  double perforation_angle = 0.0;   ///< direction of the first perforation [rad], 0 = +x
};

struct MeshOptions {
  double h_min = 0.0125;                ///< edge length at the wellbore wall and perforation tips [m]
  double h_max = 0.1;                   ///< edge length at the outer boundary [m]
  double grading_length = 0.0;          ///< distance over which h grows from h_min to h_max; 0 = up to the boundary
  double min_angle_deg = 25.0;          ///< smallest triangle angle [deg]
  std::uint64_t perturbation_seed = 0;  ///< 0: no perturbation; otherwise seeds random Steiner points
  double perturbation_density = 0.3;    ///< random Steiner points per local cell h^2 when perturbed
  bool wall_on_circle = true;           ///< put every wall vertex, the mesher's Steiner points too, on the circle
  /// Give every wall vertex at least three triangles (split_two_triangle_wall_fans):
  /// under a held load the wall stress creeps at a wall vertex with two (docs/mesh.md).
  bool split_wall_fans = true;
  /// When set, the target edge length h(x) in place of the linear grading
  /// (target_edge_length): for studies of other gradings, such as a mesh fine
  /// only along given cracks (tools/adaptive_mesh_cost.cpp). Not a spec key.
  /// The wall and the perforations are still pre-split at h_min.
  std::function<double(const Point&)> size_field{};
};

/// Checks the geometry and options; throws InputError naming the option
/// ("mesh.h_min", "geometry.wellbore_radius", ...) and value. Besides the
/// shape checks, lengths must lie in [min_length, max_length] and the
/// estimated triangle count must not exceed max_triangles, so that the
/// mesher's work and memory are bounded before it starts.
void validate(const WellboreGeometry& geometry, const MeshOptions& options);

inline constexpr double min_length = 1e-6;    ///< [m], smallest accepted geometry / mesh length
inline constexpr double max_length = 1e3;     ///< [m], largest accepted geometry / mesh length
inline constexpr double max_triangles = 4e6;  ///< largest accepted estimated_triangle_count

/// Moves every wellbore-wall vertex that is not on the circle of `radius`
/// (the points the mesher adds when it splits a wall chord lie on the chord,
/// inside the circle) radially onto it, and recomputes the patch areas. The
/// wall is then a polygon inscribed in the circle at every vertex, which the
/// curved-wall boundary condition (docs/formulation.md, "Curved wall")
/// assumes. Throws std::logic_error if a triangle would turn over.
void put_wall_vertices_on_circle(Mesh& mesh, double radius);

/// Triangles of the mesh of (geometry, options), estimated by integrating
/// 1/h(x)^2 (an equilateral triangle of side h covers sqrt(3)/4 h^2) over
/// rings around the wall and discs around the tips, without building it.
/// Calibrated on meshes the mesher built (tests/mesh/test_mesh_limits.cpp):
/// within a factor 2 of them.
double estimated_triangle_count(const WellboreGeometry& geometry, const MeshOptions& options);

/// Thrown by make_wellbore_mesh when its keep_going callback says stop.
struct MeshingStopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Target edge length h(x) at a point: h_min at the wall and tips, linear
/// growth with distance, h_max far away; options.size_field(x) when that is
/// set (validate()'s triangle estimate still assumes the linear grading).
double target_edge_length(const WellboreGeometry& geometry, const MeshOptions& options, const Point& x);

/// Meshes the domain. Deterministic: identical inputs give identical meshes.
/// `keep_going`, when given, is asked between refinement steps of the mesher
/// (every few hundred insertions); false stops meshing with MeshingStopped.
Mesh make_wellbore_mesh(const WellboreGeometry& geometry, const MeshOptions& options,
                        const std::function<bool()>& keep_going = {});

/// Direction (unit vector) of perforation k.
Point perforation_direction(const WellboreGeometry& geometry, int k);

/// Wall vertices whose star has only two triangles (a single interior edge
/// (v, w)) get a third: the far edge (w, b) of one of the two triangles (b the
/// wall neighbour; an untagged interior edge) is split at its midpoint m, with
/// the triangle across it, and v is joined to m. Works on the raw triangle
/// list (counter-clockwise triangles kept so) and the tagged edges, before
/// build_topology. Returns the number of splits.
int split_two_triangle_wall_fans(std::vector<Point>& vertices, std::vector<std::array<int, 3>>& triangles,
                                 const std::vector<TaggedEdge>& tagged);

}  // namespace sdgfrac::mesh
