#pragma once
// Perforations (docs/design.md, "Problem and defaults", paper §3): pre-existing, fully debonded (D = 1)
// straight cracks from the wellbore wall whose faces carry the wellbore
// pressure p(t). In the local frame of a crack edge the faces then carry
// S = (-p(t), 0) (S^1 = -p: a compressive normal traction). The contact
// logic of contact.hpp keeps them closed (contact) while the rock squeezes
// them harder than p. Optionally (Loading::pressure_in_new_cracks) the
// pressure also acts in new cracks connected to the wellbore.
#include <Eigen/Core>
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/riemann.hpp"

namespace sdgfrac::fracture {

/// Traction on pressurised crack faces, local frame: S = (-p, 0) (the sdg layer's).
using sdg::pressurised_face_traction;

/// The perforation edges of a mesh (EdgeTag::perforation), in edge order.
std::vector<int> perforation_edges(const mesh::Mesh& mesh);

/// Which crack edges are connected to the wellbore through crack edges: an
/// edge is connected when it touches a wellbore-wall vertex or shares a vertex
/// with a connected crack edge. `is_crack[e]` marks the crack edges
/// (perforations included); the result is false for non-crack edges.
std::vector<bool> wellbore_connected(const mesh::Mesh& mesh, const std::vector<bool>& is_crack);

}  // namespace sdgfrac::fracture
