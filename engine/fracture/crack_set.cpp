// The crack set of one realisation: which edges are cracks, when they were
// made, how they connect to the wellbore.
#include "sdgfrac/fracture/crack_set.hpp"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>

#include "sdgfrac/fracture/perforation.hpp"

namespace sdgfrac::fracture {

CrackSet::CrackSet(const mesh::Mesh& mesh, bool pressure_in_new_cracks)
    : mesh_(&mesh), pressure_in_new_cracks_(pressure_in_new_cracks) {
  slots_.resize(mesh.edge_count());
  connected_.assign(mesh.edge_count(), 0);
  for (int e : perforation_edges(mesh)) {
    Slot& s = slots_[static_cast<std::size_t>(e)];
    s.crack = true;
    s.perforation = true;
    order_.push_back(e);
  }
  update_connectivity();
}

const CrackSet::Slot& CrackSet::slot(int edge) const {
  const Slot& s = slots_.at(static_cast<std::size_t>(edge));
  if (!s.crack) throw std::invalid_argument("edge " + std::to_string(edge) + " is not a crack");
  return s;
}

std::vector<int> CrackSet::crack_edges() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return edges_in_mesh_order_unlocked();
}

// Concurrent tents may add cracks in any order; every listing (and so every
// sum over crack edges) goes by mesh edge index so that results do not
// depend on the thread count.
std::vector<int> CrackSet::edges_in_mesh_order_unlocked() const {
  std::vector<int> sorted = order_;
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

std::size_t CrackSet::crack_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return order_.size();
}

std::vector<bool> CrackSet::cracked_edges_unlocked() const {
  std::vector<bool> flags(slots_.size(), false);
  for (int e : order_) flags[static_cast<std::size_t>(e)] = true;
  return flags;
}

std::vector<bool> CrackSet::cracked_edges() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return cracked_edges_unlocked();
}

std::vector<int> CrackSet::crack_edges_at(int vertex) const {
  std::vector<int> edges;
  for (int k = mesh_->vertex_edge_offset.at(static_cast<std::size_t>(vertex));
       k < mesh_->vertex_edge_offset[static_cast<std::size_t>(vertex) + 1]; ++k)
    if (is_crack(mesh_->vertex_edges[k])) edges.push_back(mesh_->vertex_edges[k]);
  return edges;
}

bool CrackSet::connected_to_wellbore(int edge) const {
  slot(edge);  // a crack edge
  return std::atomic_ref<std::uint8_t>(const_cast<std::uint8_t&>(connected_[static_cast<std::size_t>(edge)]))
      .load(std::memory_order_relaxed);
}

bool CrackSet::pressurised(int edge) const {
  if (slot(edge).perforation) return true;
  return pressure_in_new_cracks_ && connected_to_wellbore(edge);
}

void CrackSet::add(int edge, double created) {
  const auto& e = mesh_->edges.at(static_cast<std::size_t>(edge));
  if (e.tag != mesh::EdgeTag::interior)
    throw std::invalid_argument("add_crack: edge " + std::to_string(edge) + " is not an interior edge");
  if (is_crack(edge)) throw std::invalid_argument("add_crack: edge " + std::to_string(edge) + " is already a crack");
  std::lock_guard<std::mutex> lock(mutex_);
  slots_[static_cast<std::size_t>(edge)] = Slot{true, false, created};
  order_.push_back(edge);
  update_connectivity();
}

void CrackSet::update_connectivity() {
  const std::vector<bool> flags = wellbore_connected(*mesh_, cracked_edges_unlocked());
  for (std::size_t e = 0; e < flags.size(); ++e)
    std::atomic_ref<std::uint8_t>(connected_[e]).store(flags[e] ? 1 : 0, std::memory_order_relaxed);
}

}  // namespace sdgfrac::fracture
