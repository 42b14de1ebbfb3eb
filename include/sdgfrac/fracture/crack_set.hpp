#pragma once
// The crack set of one realisation: which mesh edges are cracks, when each
// was made, which are perforations, how they connect (to one another at
// vertices, and to the wellbore wall through crack edges) and so which
// carry the wellbore pressure on their faces. No state along the edges:
// that is the interface state's (crack_interface_state.hpp); CrackInterface
// (crack_interface.hpp) holds both.
//
// Perforation edges of the mesh (EdgeTag::perforation) are cracks from the
// start, made at time 0. add() makes an interior edge a crack.
//
// Threads: the flags of an edge live in a fixed slot per mesh edge, so
// is_crack() / created() on one edge never race with add() of another
// (concurrent tents have disjoint stars and add only edges of their own);
// the wellbore-connection flags, which add() may change on any edge, are
// atomics; the list of crack edges is guarded by a mutex (add() from
// concurrent tents is safe).
#include <cstdint>
#include <mutex>
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"

namespace sdgfrac::fracture {

class CrackSet {
 public:
  /// The perforation edges of `mesh` are the first cracks. With
  /// `pressure_in_new_cracks` (Loading::pressure_in_new_cracks) a crack
  /// connected to the wellbore is pressurised as well as the perforations.
  explicit CrackSet(const mesh::Mesh& mesh, bool pressure_in_new_cracks = false);
  CrackSet(const CrackSet&) = delete;
  CrackSet& operator=(const CrackSet&) = delete;

  const mesh::Mesh& mesh() const { return *mesh_; }

  bool is_crack(int edge) const { return slots_.at(static_cast<std::size_t>(edge)).crack; }
  /// Pre-existing crack from the wellbore wall (mesh EdgeTag::perforation).
  bool is_perforation(int edge) const { return slot(edge).perforation; }
  /// Time the crack was made [s] (0 for perforations).
  double created(int edge) const { return slot(edge).created; }

  /// Crack edges by mesh edge index (deterministic whatever the thread count).
  std::vector<int> crack_edges() const;
  std::size_t crack_count() const;
  /// Flag per mesh edge (for best_aligned_edge's exclusion).
  std::vector<bool> cracked_edges() const;
  /// The crack edges at a vertex, in the mesh's order of the vertex's edges.
  std::vector<int> crack_edges_at(int vertex) const;

  /// True when the crack reaches the wellbore wall through crack edges
  /// (perforation.hpp, wellbore_connected).
  bool connected_to_wellbore(int edge) const;
  /// True when the open faces of this crack carry the wellbore pressure: a
  /// perforation, or with pressure_in_new_cracks a crack connected to the wellbore.
  bool pressurised(int edge) const;

  /// Makes an interior edge a crack made at `created`. Throws
  /// std::invalid_argument if the edge is not interior or already a crack.
  void add(int edge, double created);

 private:
  struct Slot {
    bool crack = false;
    bool perforation = false;
    double created = 0;  ///< [s]
  };
  const Slot& slot(int edge) const;  // throws std::invalid_argument if not a crack
  std::vector<int> edges_in_mesh_order_unlocked() const;
  std::vector<bool> cracked_edges_unlocked() const;
  void update_connectivity();  // with mutex_ held

  const mesh::Mesh* mesh_;
  bool pressure_in_new_cracks_;
  std::vector<Slot> slots_;              ///< one per mesh edge
  std::vector<int> order_;               ///< crack edges in creation order (guarded by mutex_)
  mutable std::mutex mutex_;             ///< serialises add and the readers of order_
  std::vector<std::uint8_t> connected_;  ///< per mesh edge, accessed through std::atomic_ref
};

}  // namespace sdgfrac::fracture
