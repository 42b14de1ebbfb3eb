#pragma once
// A realisation on an h-adaptive mesh (numerics.adaptive_mesh;
// docs/adaptivity.md): run_realisation's run, on working meshes of
// AdaptiveRefinement (adaptive_refinement.hpp) instead of the default mesh.
//
// The run goes in segments between flat fronts every
// numerics.adaptive_interval (the checks). On every flat front the crack
// edges made since the last check must satisfy the refinement's rule (crack
// edges of the default mesh, with whole default stars at both ends); on a
// check the region the cracks and the indicator need is computed. Then:
//  - the rule broken: the segment is redone from the last check's front, on
//    the mesh refined for what the broken segment grew (its energy history,
//    snapshots and stop record dropped; its tents still count in the cost);
//  - a larger region needed: the front is moved onto the new working mesh
//    (sdg::transfer_front: the default mesh's triangles copied exactly, the
//    rest by L2 projection), the crack state carried over
//    (fracture/crack_transfer.hpp), and the run goes on from there;
//  - otherwise the front is kept as the point to go back to.
// The result is on the default mesh: result.mesh, the crack network, the
// growth events and the field snapshots (transferred to it) use its numbers.
#include <functional>

#include "sdgfrac/engine/realisation.hpp"

namespace sdgfrac {

/// The run of `spec` on an adaptive mesh, for run_realisation after it has
/// made result.mesh (the default mesh) and result.vertex_strength: fills the
/// rest of the result but wall_time. Returns false when keep_going stopped it.
bool run_adaptive_realisation(const RealisationSpec& spec, RealisationResult& result,
                              const std::function<bool()>& keep_going);

}  // namespace sdgfrac
