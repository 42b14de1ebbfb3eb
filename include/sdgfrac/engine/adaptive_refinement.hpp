#pragma once
// The mesh policy of an h-adaptive run (numerics.adaptive_mesh;
// docs/adaptivity.md). The run works on mesh::AdaptiveMesh: the default
// mesh's own triangles in a fine region, coarser elsewhere. The fine region
// holds the nucleation disc (out to the perforation tips, plus
// numerics.adaptive_band), `numerics.adaptive_rings` rings of triangles
// around every crack vertex, and the same around default vertices where the
// working front's stress comes within numerics.adaptive_margin of their
// strength (the refinement indicator). It only grows.
//
// The rule that keeps an adaptive run's cracks the default mesh's: every
// crack edge is a default edge and both its vertices are "surrounded" (their
// whole default star is in the working mesh, unsplit), from the moment the
// edge is made. A segment of the run that breaks the rule is redone from the
// last flat front checked, on a mesh refined around what it grew
// (adaptive_realisation.cpp).
#include <memory>
#include <vector>

#include "sdgfrac/engine/realisation_spec.hpp"
#include "sdgfrac/fracture/crack_set.hpp"
#include "sdgfrac/fracture/damage.hpp"
#include "sdgfrac/mesh/adaptive_mesh.hpp"
#include "sdgfrac/sdg/front_solution.hpp"

namespace sdgfrac {

class AdaptiveRefinement {
 public:
  /// Starts from the region of the nucleation disc alone. `default_mesh`
  /// and `spec` must outlive this; `default_strength` is s_bar per default vertex.
  AdaptiveRefinement(const RealisationSpec& spec, const mesh::Mesh& default_mesh, std::vector<double> default_strength);

  const mesh::Mesh& default_mesh() const { return *default_; }
  /// The working mesh now (shared: a snapshot keeps the mesh its front is on).
  const mesh::AdaptiveMesh& working() const { return *working_; }
  std::shared_ptr<const mesh::AdaptiveMesh> working_ptr() const { return working_; }
  const std::vector<char>& region() const { return region_; }
  int remeshes() const { return remeshes_; }

  /// s_bar per working vertex: the default vertex's, +inf at coarse Steiner
  /// points (the rule keeps cracks away from them).
  std::vector<double> working_strength() const;
  /// Per default vertex / edge: its working number, -1 when it has none.
  const std::vector<int>& working_vertex() const { return working_vertex_; }
  const std::vector<int>& working_edge() const { return working_edge_; }

  /// The rule for a crack edge of the working mesh (file comment).
  bool allowed_crack(int working_edge) const;
  /// The region that the crack edges of `cracks` (on the working mesh) and
  /// the default vertices `indicated` need, joined with the current one. A
  /// crack vertex that is not a default vertex stands for its nearest one.
  std::vector<char> needed(const fracture::CrackSet& cracks, const std::vector<int>& indicated) const;
  /// The refinement indicator on a flat front of the working mesh: default
  /// vertices (not on the outer boundary) outside the working mesh, or in it
  /// without their whole star, whose stress by the working front (the point
  /// value; the star average on the region's edge) has an effective stress
  /// (8) of at least margin s_bar on some plane.
  std::vector<int> indicated(const sdg::FrontSolution& front, const fracture::ShearCriterion& criterion) const;
  /// Makes the working mesh of `region`. Returns false (and changes nothing)
  /// when it is the current region.
  bool refine(std::vector<char> region);

 private:
  void index_working_mesh();

  const RealisationSpec* spec_;
  const mesh::Mesh* default_;
  std::vector<double> default_strength_;
  std::vector<char> region_;
  std::shared_ptr<const mesh::AdaptiveMesh> working_;
  int remeshes_ = 0;
  // Of the working mesh:
  std::vector<int> working_vertex_, working_edge_;
  std::vector<char> surrounded_;  ///< per working vertex
  struct Probe {
    int vertex;    ///< default vertex outside the working mesh
    int triangle;  ///< working triangle holding it
    Eigen::Vector3d barycentric;
  };
  std::vector<Probe> probes_;
};

}  // namespace sdgfrac
