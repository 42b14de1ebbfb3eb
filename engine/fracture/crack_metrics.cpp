// Crack-network metrics (docs/design.md, "Metrics").
#include "sdgfrac/fracture/crack_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>

namespace sdgfrac::fracture {

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// The crack graph: which network edges belong to it, and its components.
struct CrackGraph {
  std::vector<int> mesh_edge;                     // per network edge
  std::vector<bool> in_graph;                     // perforation, or new with D >= crack_damage
  std::vector<bool> perforation;                  // pre-existing
  std::vector<int> component;                     // per network edge (of the graph), -1 if not in the graph
  std::vector<std::vector<int>> perforations_of;  // per component root: its perforations, ascending
  std::vector<int> degree;                        // per mesh vertex
  std::vector<std::vector<int>> incident;         // per mesh vertex: graph edges (network indices)
};

bool on_wall(const mesh::Mesh& mesh, int v) { return mesh.vertex_tags[v] & mesh::vertex_wellbore_wall; }

CrackGraph build_graph(const mesh::Mesh& mesh, const CrackNetwork& net, const NetworkOptions& opt) {
  CrackGraph g;
  const std::size_t n = net.edges.size();
  if (net.damage.size() != n) throw std::invalid_argument("crack network: one damage value per edge expected");
  g.mesh_edge = network_mesh_edges(mesh, net);
  g.in_graph.assign(n, false);
  g.perforation.assign(n, false);
  g.degree.assign(mesh.vertex_count(), 0);
  g.incident.assign(mesh.vertex_count(), {});
  for (std::size_t i = 0; i < n; ++i) {
    g.perforation[i] = mesh.edges[g.mesh_edge[i]].tag == mesh::EdgeTag::perforation;
    g.in_graph[i] = g.perforation[i] || net.damage[i] >= opt.crack_damage;
    if (!g.in_graph[i]) continue;
    for (int v : net.edges[i]) ++g.degree[v], g.incident[v].push_back(static_cast<int>(i));
  }
  UnionFind uf(n);
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    if (on_wall(mesh, static_cast<int>(v))) continue;  // the hole does not join cracks
    const auto& inc = g.incident[v];
    for (std::size_t k = 1; k < inc.size(); ++k) uf.unite(inc[0], inc[k]);
  }
  g.component.assign(n, -1);
  g.perforations_of.assign(n, {});
  auto attach = [&](int component, int k) {
    auto& list = g.perforations_of[component];
    if (std::find(list.begin(), list.end(), k) == list.end())
      list.insert(std::upper_bound(list.begin(), list.end(), k), k);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!g.in_graph[i]) continue;
    g.component[i] = uf.find(static_cast<int>(i));
    if (g.perforation[i]) attach(g.component[i], mesh.edges[g.mesh_edge[i]].perforation);
  }
  // The near-tip process zone: a crack with a vertex (off the wall) within
  // process_zone_length of a perforation tip, inside the cone of half-angle
  // process_zone_half_angle about the perforation's direction, started at
  // that tip (docs/fracture.md, "Crack-network metrics").
  if (opt.process_zone_length > 0) {
    const double cos_half = std::cos(opt.process_zone_half_angle);
    for (std::size_t k = 0; k < mesh.perforation_tips.size(); ++k) {
      const Eigen::Vector2d tip = mesh.vertices[mesh.perforation_tips[k]];
      const Eigen::Vector2d root =
          k < mesh.perforation_roots.size() ? mesh.vertices[mesh.perforation_roots[k]] : opt.wellbore_centre;
      const Eigen::Vector2d along = (tip - root).normalized();
      for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
        if (g.incident[v].empty() || on_wall(mesh, static_cast<int>(v))) continue;
        const Eigen::Vector2d r = mesh.vertices[v] - tip;
        const double distance = r.norm();
        if (!(distance > 0 && distance <= opt.process_zone_length && r.dot(along) >= distance * cos_half)) continue;
        for (int i : g.incident[v])
          if (!g.perforation[i]) attach(g.component[i], static_cast<int>(k));
      }
    }
  }
  return g;
}

double edge_length(const mesh::Mesh& mesh, const std::array<int, 2>& e) {
  return (mesh.vertices[e[1]] - mesh.vertices[e[0]]).norm();
}

int perforation_count(const mesh::Mesh& mesh) {
  int count = static_cast<int>(mesh.perforation_tips.size());
  for (const auto& e : mesh.edges)
    if (e.tag == mesh::EdgeTag::perforation) count = std::max(count, e.perforation + 1);
  return count;
}

}  // namespace

std::vector<int> network_mesh_edges(const mesh::Mesh& mesh, const CrackNetwork& net) {
  std::vector<int> ids;
  ids.reserve(net.edges.size());
  for (const auto& [a, b] : net.edges) {
    int found = -1;
    for (int k = mesh.vertex_edge_offset.at(a); k < mesh.vertex_edge_offset[a + 1]; ++k) {
      const auto& v = mesh.edges[mesh.vertex_edges[k]].vertices;
      if ((v[0] == a && v[1] == b) || (v[0] == b && v[1] == a)) found = mesh.vertex_edges[k];
    }
    if (found < 0)
      throw std::invalid_argument("crack network edge (" + std::to_string(a) + ", " + std::to_string(b) +
                                  ") is not a mesh edge");
    ids.push_back(found);
  }
  return ids;
}

std::vector<double> perforation_growth(const mesh::Mesh& mesh, const CrackNetwork& net, const NetworkOptions& opt) {
  const CrackGraph g = build_graph(mesh, net, opt);
  std::vector<double> growth(perforation_count(mesh), 0.0);
  // A component joining several perforations grows each of them.
  for (std::size_t i = 0; i < net.edges.size(); ++i)
    if (g.in_graph[i] && !g.perforation[i])
      for (int k : g.perforations_of[g.component[i]]) growth[k] += edge_length(mesh, net.edges[i]);
  return growth;
}

void assign_perforations(const mesh::Mesh& mesh, CrackNetwork& net, const NetworkOptions& opt) {
  const CrackGraph g = build_graph(mesh, net, opt);
  net.perforation.assign(net.edges.size(), -1);
  for (std::size_t i = 0; i < net.edges.size(); ++i) {
    if (g.in_graph[i]) {
      const auto& list = g.perforations_of[g.component[i]];
      net.perforation[i] = list.empty() ? -1 : list.front();
      continue;
    }
    // A partly damaged edge touching a perforation network (off the wall) belongs to it.
    for (int v : net.edges[i]) {
      if (on_wall(mesh, v)) continue;
      for (int j : g.incident[v]) {
        const auto& list = g.perforations_of[g.component[j]];
        const int k = list.empty() ? -1 : list.front();
        if (k >= 0 && (net.perforation[i] < 0 || k < net.perforation[i])) net.perforation[i] = k;
      }
    }
  }
}

void network_metrics(const mesh::Mesh& mesh, const CrackNetwork& net, const NetworkOptions& opt, NetworkMetrics& m) {
  const CrackGraph g = build_graph(mesh, net, opt);
  const std::size_t n = net.edges.size();
  const int P = perforation_count(mesh);
  const std::vector<double> growth = perforation_growth(mesh, net, opt);

  const auto& perfs_of = g.perforations_of;  // per component (a component can join several)

  m.perforations.resize(P);
  for (int k = 0; k < P; ++k) {
    m.perforations[k].index = k;
    m.perforations[k].active = growth[k] >= opt.activation_length;
    m.perforations[k].fracture_length = 0;
    m.perforations[k].radial_reach = 0;
  }
  m.fracture_length = m.damage_weighted_length = m.radial_reach = 0;
  auto reach = [&](int v) { return (mesh.vertices[v] - opt.wellbore_centre).norm() - opt.wellbore_radius; };
  for (std::size_t i = 0; i < n; ++i) {
    const double L = edge_length(mesh, net.edges[i]);
    if (!g.perforation[i]) {
      m.damage_weighted_length += net.damage[i] * L;
      if (net.damage[i] >= opt.full_damage) m.fracture_length += L;
    }
    if (!g.in_graph[i]) continue;
    for (int k : perfs_of[g.component[i]]) {
      auto& pm = m.perforations[k];
      if (!g.perforation[i] && net.damage[i] >= opt.full_damage) pm.fracture_length += L;
      for (int v : net.edges[i]) pm.radial_reach = std::max(pm.radial_reach, reach(v));
    }
  }
  m.active_perforations = 0;
  for (const auto& pm : m.perforations) {
    m.active_perforations += pm.active ? 1 : 0;
    m.radial_reach = std::max(m.radial_reach, pm.radial_reach);
  }

  // Components without perforations: microcracks.
  std::vector<bool> counted(n, false);
  m.microcracks = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (g.in_graph[i] && perfs_of[g.component[i]].empty() && !counted[g.component[i]])
      counted[g.component[i]] = true, ++m.microcracks;

  // Branching events.
  m.branching_events = 0;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    if (g.degree[v] >= 3 && !on_wall(mesh, static_cast<int>(v))) ++m.branching_events;

  // Branches of new crack edges between special vertices.
  auto special = [&](int v) {
    if (g.degree[v] != 2 || on_wall(mesh, v)) return true;
    return g.perforation[g.incident[v][0]] != g.perforation[g.incident[v][1]];
  };
  auto other = [&](int i, int v) { return net.edges[i][0] == v ? net.edges[i][1] : net.edges[i][0]; };
  std::vector<bool> visited(n, false);
  int branches = 0;
  auto walk = [&](int v, int i) {  // from vertex v along graph edge i to the next special vertex
    while (true) {
      visited[i] = true;
      const int w = other(i, v);
      if (special(w)) return;
      const int next = g.incident[w][0] == i ? g.incident[w][1] : g.incident[w][0];
      if (visited[next]) return;  // closed loop
      v = w, i = next;
    }
  };
  auto connected_to_perforation = [&](int i) { return !perfs_of[g.component[i]].empty(); };
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    if (!special(static_cast<int>(v)) || g.degree[v] == 0) continue;
    for (int i : g.incident[v])
      if (!g.perforation[i] && !visited[i]) {
        walk(static_cast<int>(v), i);
        if (connected_to_perforation(i)) ++branches;
      }
  }
  for (std::size_t i = 0; i < n; ++i)  // loops with no special vertex
    if (g.in_graph[i] && !g.perforation[i] && !visited[i]) {
      walk(net.edges[i][0], static_cast<int>(i));
      if (connected_to_perforation(static_cast<int>(i))) ++branches;
    }
  m.crack_count = branches;
}

CrackNetwork network_at(const CrackNetwork& net, double t) {
  if (net.damaged_at.size() != net.edges.size())
    throw std::invalid_argument("network_at: the network has no damaged_at times");
  CrackNetwork at = net;
  for (std::size_t i = 0; i < at.edges.size(); ++i)
    if (!(net.damaged_at[i] <= t)) at.damage[i] = 0.0;
  return at;
}

void activation_from_damage_times(const mesh::Mesh& mesh, const CrackNetwork& net, const NetworkOptions& opt,
                                  const std::function<double(double)>& pressure, NetworkMetrics& m) {
  if (net.damaged_at.size() != net.edges.size())
    throw std::invalid_argument("activation_from_damage_times: the network has no damaged_at times");
  std::vector<double> times;
  for (double t : net.damaged_at)
    if (std::isfinite(t)) times.push_back(t);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  const std::size_t P = static_cast<std::size_t>(perforation_count(mesh));
  if (m.perforations.size() < P) m.perforations.resize(P);
  m.breakdown_pressure = std::numeric_limits<double>::quiet_NaN();
  if (times.empty()) {
    for (std::size_t k = 0; k < P; ++k) m.perforations[k].activation_time = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  std::map<std::size_t, std::vector<double>> growth_cache;  // the bisections of all perforations share probes
  auto growth_at = [&](std::size_t i) -> const std::vector<double>& {
    auto it = growth_cache.find(i);
    if (it == growth_cache.end())
      it = growth_cache.emplace(i, perforation_growth(mesh, network_at(net, times[i]), opt)).first;
    return it->second;
  };
  const std::vector<double>& final_growth = growth_at(times.size() - 1);  // std::map: references stay valid
  double first = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < P; ++k) {
    PerforationMetrics& pm = m.perforations[k];
    pm.index = static_cast<int>(k);
    pm.activation_time = std::numeric_limits<double>::quiet_NaN();
    if (!(final_growth[k] >= opt.activation_length)) continue;
    std::size_t lo = 0, hi = times.size() - 1;  // growth reaches L_act at hi, find the first such index
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (growth_at(mid)[k] >= opt.activation_length)
        hi = mid;
      else
        lo = mid + 1;
    }
    pm.activation_time = times[lo];
    first = std::min(first, times[lo]);
  }
  if (std::isfinite(first)) m.breakdown_pressure = pressure(first);
}

}  // namespace sdgfrac::fracture
