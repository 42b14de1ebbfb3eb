// Perforations and the wellbore-connected part of the crack network.
#include "sdgfrac/fracture/perforation.hpp"

#include <stdexcept>

namespace sdgfrac::fracture {

std::vector<int> perforation_edges(const mesh::Mesh& mesh) {
  std::vector<int> edges;
  for (std::size_t e = 0; e < mesh.edge_count(); ++e)
    if (mesh.edges[e].tag == mesh::EdgeTag::perforation) edges.push_back(static_cast<int>(e));
  return edges;
}

std::vector<bool> wellbore_connected(const mesh::Mesh& mesh, const std::vector<bool>& is_crack) {
  if (is_crack.size() != mesh.edge_count())
    throw std::invalid_argument("wellbore_connected: one flag per mesh edge expected");
  std::vector<bool> connected(mesh.edge_count(), false), reached(mesh.vertex_count(), false);
  std::vector<int> stack;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    if (mesh.vertex_tags[v] & mesh::vertex_wellbore_wall) reached[v] = true, stack.push_back(static_cast<int>(v));
  while (!stack.empty()) {  // flood fill over crack edges from the wall
    const int v = stack.back();
    stack.pop_back();
    for (int k = mesh.vertex_edge_offset[v]; k < mesh.vertex_edge_offset[v + 1]; ++k) {
      const int e = mesh.vertex_edges[k];
      if (!is_crack[e]) continue;
      connected[e] = true;
      const auto& ev = mesh.edges[e].vertices;
      const int far = ev[0] == v ? ev[1] : ev[0];
      if (!reached[far]) reached[far] = true, stack.push_back(far);
    }
  }
  return connected;
}

}  // namespace sdgfrac::fracture
