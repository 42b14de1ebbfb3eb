// The crack state carried from one mesh to another (crack_transfer.hpp).
#include "sdgfrac/fracture/crack_transfer.hpp"

#include <stdexcept>
#include <string>

namespace sdgfrac::fracture {

namespace {

int renumber(const std::vector<int>& map, int i, const char* what) {
  if (i < 0) return -1;
  const int out = static_cast<std::size_t>(i) < map.size() ? map[static_cast<std::size_t>(i)] : -1;
  if (out < 0)
    throw std::invalid_argument(std::string("crack transfer: ") + what + " " + std::to_string(i) + " has no number");
  return out;
}

GrowthEvent renumbered(GrowthEvent e, const std::vector<int>& vertex, const std::vector<int>& edge) {
  e.vertex = renumber(vertex, e.vertex, "event vertex");
  e.edge = renumber(edge, e.edge, "event edge");
  e.from_vertex = renumber(vertex, e.from_vertex, "event vertex");
  return e;
}

}  // namespace

CarriedCracks carry_cracks(const CrackInterface& cracks, const CrackGrowth& growth,
                           const std::vector<int>& vertex_number, const std::vector<int>& edge_number) {
  const mesh::Mesh& m = cracks.mesh();
  CarriedCracks out;
  for (int e : cracks.crack_set().crack_edges()) {
    CarriedCracks::CrackEdge c;
    c.edge = renumber(edge_number, e, "crack edge");
    for (int i = 0; i < 2; ++i)
      c.vertices[static_cast<std::size_t>(i)] = renumber(
          vertex_number, m.edges[static_cast<std::size_t>(e)].vertices[static_cast<std::size_t>(i)], "crack vertex");
    c.created = cracks.crack_set().created(e);
    c.made_at = growth.made_at(e);
    c.perforation = cracks.crack_set().is_perforation(e);
    c.points = cracks.state().points(e);
    c.damaged_at = cracks.state().damaged_at(e);
    out.edges.push_back(std::move(c));
  }
  for (std::size_t v = 0; v < m.vertex_count(); ++v)
    if (vertex_number[v] >= 0) out.arrivals.emplace_back(vertex_number[v], growth.arrival(static_cast<int>(v)));
  for (const GrowthEvent& e : growth.events()) out.events.push_back(renumbered(e, vertex_number, edge_number));
  out.deferred = growth.deferred();
  return out;
}

void restore_cracks(const CarriedCracks& carried, CrackInterface& cracks, CrackGrowth& growth,
                    const std::vector<int>& vertex_of, const std::vector<int>& edge_of) {
  const mesh::Mesh& m = cracks.mesh();
  std::vector<std::pair<int, double>> made_at;
  for (const CarriedCracks::CrackEdge& c : carried.edges) {
    const int e = renumber(edge_of, c.edge, "crack edge");
    const auto& v = m.edges[static_cast<std::size_t>(e)].vertices;
    if (v[0] != renumber(vertex_of, c.vertices[0], "crack vertex") ||
        v[1] != renumber(vertex_of, c.vertices[1], "crack vertex"))
      throw std::invalid_argument("crack transfer: crack edge " + std::to_string(c.edge) +
                                  " runs the other way on the target mesh");
    if (c.perforation != cracks.crack_set().is_crack(e))
      throw std::invalid_argument("crack transfer: the meshes disagree on perforation edge " + std::to_string(c.edge));
    if (!c.perforation) {
      // A crack made by growth: made here with its own making time, then its points put back.
      cracks.add_crack(e, c.created, c.created);
      made_at.emplace_back(e, c.made_at);
    }
    cracks.state().restore_edge(e, c.points, c.damaged_at);
  }
  std::vector<std::pair<int, CrackArrival>> arrivals;
  for (const auto& [v, a] : carried.arrivals)
    if (static_cast<std::size_t>(v) < vertex_of.size() && vertex_of[static_cast<std::size_t>(v)] >= 0)
      arrivals.emplace_back(vertex_of[static_cast<std::size_t>(v)], a);
  std::vector<GrowthEvent> events;
  for (const GrowthEvent& e : carried.events) events.push_back(renumbered(e, vertex_of, edge_of));
  growth.restore(made_at, arrivals, std::move(events), carried.deferred);
}

}  // namespace sdgfrac::fracture
