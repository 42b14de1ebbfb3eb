// The crack interfaces of one realisation: a new crack in both parts, and the network of the result.
#include "sdgfrac/fracture/crack_interface.hpp"

#include <algorithm>

namespace sdgfrac::fracture {

void CrackInterface::add_crack(int edge, double tau_vertex0, double tau_vertex1) {
  // The set first: it checks the edge and changes nothing if it throws. Until
  // the points are made only this thread can see the new edge (it is in the
  // star of this thread's tent; the sums over crack edges run on flat fronts).
  set_.add(edge, std::min(tau_vertex0, tau_vertex1));
  state_.start_edge(edge, tau_vertex0, tau_vertex1);
}

CrackNetwork CrackInterface::network() const {
  const mesh::Mesh& m = set_.mesh();
  const EdgeQuadrature& rule = state_.quadrature();
  CrackNetwork net;
  for (int e : set_.crack_edges()) {
    const std::vector<InterfacePoint>& p = state_.points(e);
    net.edges.push_back(m.edges[static_cast<std::size_t>(e)].vertices);
    double D = 0, opening = 0;
    for (std::size_t q = 0; q < p.size(); ++q)
      D += rule.weights[q] * p[q].damage, opening += rule.weights[q] * p[q].jump[0];
    net.damage.push_back(D);
    net.opening.push_back(opening);
    net.perforation.push_back(m.edges[static_cast<std::size_t>(e)].perforation);
    net.damaged_at.push_back(state_.damaged_at(e));
  }
  return net;
}

}  // namespace sdgfrac::fracture
