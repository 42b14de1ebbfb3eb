#pragma once
// The working mesh of an h-adaptive run (docs/adaptivity.md): the default
// mesh's own triangles in a fine region (where cracks nucleate, grow and are
// about to grow) and a coarser constrained Delaunay mesh, graded away from
// the fine region, everywhere else. The Weibull strengths live on the
// default mesh's vertices and cracks run along its edges only, so inside the
// fine region the working mesh is the default mesh, vertex for vertex and
// edge for edge; the maps below carry the default mesh's numbers.
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"

namespace sdgfrac::mesh {

struct AdaptiveMesh {
  Mesh mesh;
  std::vector<int>
      default_vertex;  ///< per vertex: the default mesh's vertex at that point, or -1 (a coarse Steiner point)
  std::vector<int>
      default_triangle;           ///< per triangle: the default mesh's triangle, or -1 (coarse, or a split fine one)
  std::vector<int> default_edge;  ///< per edge: the default mesh's edge with the same two vertices, or -1
  /// Fine triangles whose edge on the fine region's boundary the coarse
  /// mesher split (it may, to keep its angle bound); each is replaced by a
  /// fan from its opposite vertex. They lie on the region's outer ring,
  /// which the band keeps away from the cracks.
  int split_fine_triangles = 0;
};

/// How the coarse part grows away from the fine region.
struct CoarseningOptions {
  double rate = 0.5;  ///< target edge length grows by `rate` metres per metre of distance from the fine region
};

/// The fine region (per default-mesh triangle, 1 = fine): every triangle with
/// a vertex within `band` of the nucleation disc |x| <= nucleation_radius or
/// of a vertex in `crack_vertices`, and every triangle within `rings` rings
/// of a crack vertex (ring 1: the vertex's star; ring k + 1: the triangles
/// touching a vertex of ring k), closed by every triangle whose three
/// vertices all belong to fine triangles (no notches of one triangle).
std::vector<char> fine_region(const Mesh& default_mesh, double nucleation_radius,
                              const std::vector<int>& crack_vertices, double band, int rings = 0);

/// The working mesh for `fine`. The coarse part is meshed by CGAL's
/// constrained Delaunay mesher with the default mesh's angle bound, inside
/// the fine region's boundary edges and the default mesh's outer boundary,
/// with h(x) = max(h_def(x), min(h_max, min_y h_def(y) + rate |x - y|)), y
/// over the fine region's boundary vertices and h_def the default mesh's
/// target_edge_length(). Throws std::invalid_argument if `fine` has the
/// wrong size or leaves out a triangle touching the wall or a perforation.
/// Deterministic.
AdaptiveMesh make_adaptive_mesh(const Mesh& default_mesh, const std::vector<char>& fine,
                                const WellboreGeometry& geometry, const MeshOptions& default_options,
                                const CoarseningOptions& coarsening = {});

}  // namespace sdgfrac::mesh
