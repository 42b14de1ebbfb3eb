// The crack state carried from one mesh to another (crack_transfer.hpp): a
// default mesh and an adaptive working mesh of it share the crack edges, and
// the carried state comes back as it left, in both directions.
#include <gtest/gtest.h>

#include <stdexcept>

#include "sdgfrac/fracture/crack_transfer.hpp"
#include "sdgfrac/mesh/adaptive_mesh.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"

using namespace sdgfrac;
using namespace sdgfrac::fracture;
using sdg::Loading;

namespace {

mesh::MeshOptions coarse() {
  mesh::MeshOptions m;
  m.h_min = 0.02;
  m.h_max = 0.15;
  return m;
}

const mesh::Mesh& default_mesh() {
  static const mesh::Mesh m = mesh::make_wellbore_mesh(mesh::WellboreGeometry{}, coarse());
  return m;
}

/// The vertex of m nearest x.
int nearest_vertex(const mesh::Mesh& m, const mesh::Point& x) {
  std::size_t best = 0;
  for (std::size_t v = 1; v < m.vertex_count(); ++v)
    if ((m.vertices[v] - x).norm() < (m.vertices[best] - x).norm()) best = v;
  return static_cast<int>(best);
}

/// The working mesh of the perforation tips' disc and 3 rings around (0.3, 0.05).
const mesh::AdaptiveMesh& working() {
  static const mesh::AdaptiveMesh w = [] {
    const mesh::Mesh& d = default_mesh();
    const int near = nearest_vertex(d, mesh::Point(0.3, 0.05));
    return mesh::make_adaptive_mesh(d, mesh::fine_region(d, 0.2, {near}, 0.0, 3), mesh::WellboreGeometry{}, coarse());
  }();
  return w;
}

/// working number of every default vertex / edge (-1: none).
std::vector<int> inverse(const std::vector<int>& map, std::size_t n) {
  std::vector<int> out(n, -1);
  for (std::size_t i = 0; i < map.size(); ++i)
    if (map[i] >= 0) out[static_cast<std::size_t>(map[i])] = static_cast<int>(i);
  return out;
}

std::vector<int> identity(std::size_t n) {
  std::vector<int> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<int>(i);
  return out;
}

Eigen::Matrix2d tension_along_y() {
  Eigen::Matrix2d s;
  s << 0, 0, 0, 8e6;
  return s;
}

/// Cracks grown on the default mesh from a vertex between the tips' disc and
/// the ringed vertex, with made-up point states of every crack edge.
struct Grown {
  CrackInterface cracks{default_mesh(), DamageModel{}, Loading{},
                        std::vector<double>(default_mesh().vertex_count(), 3e6)};
  CrackGrowth growth{cracks};
  Grown() {
    const int v = nearest_vertex(default_mesh(), mesh::Point(0.17, 0.05));
    auto front = [](int) { return 1e-6; };
    EXPECT_FALSE(growth.check_vertex(v, 2e-6, tension_along_y(), front).empty());
    growth.check_vertex(v, 3e-6, tension_along_y(), front);  // the other way along the line
    int q = 0;
    for (int e : cracks.crack_set().crack_edges()) {
      std::vector<InterfacePoint> points = cracks.state().points(e);
      for (InterfacePoint& p : points) {
        p.damage = cracks.crack_set().is_perforation(e) ? 1.0 : 0.1 * (++q % 7);
        p.jump = Eigen::Vector2d(1e-6 * q, -2e-7 * q);
        p.dissipated = 0.5 * q, p.fluid_work = 0.25 * q;
      }
      cracks.state().restore_edge(e, points, cracks.crack_set().is_perforation(e) ? 0.0 : 1e-3 * q);
    }
  }
};

void expect_same_cracks(const CrackInterface& a, const CrackGrowth& ga, const std::vector<int>& a_to_b_vertex,
                        const std::vector<int>& a_to_b_edge, const CrackInterface& b, const CrackGrowth& gb) {
  ASSERT_EQ(a.crack_set().crack_count(), b.crack_set().crack_count());
  for (int e : a.crack_set().crack_edges()) {
    const int f = a_to_b_edge[static_cast<std::size_t>(e)];
    ASSERT_GE(f, 0);
    ASSERT_TRUE(b.crack_set().is_crack(f));
    EXPECT_EQ(a.crack_set().created(e), b.crack_set().created(f));
    EXPECT_EQ(ga.made_at(e), gb.made_at(f));
    EXPECT_EQ(a.state().damaged_at(e), b.state().damaged_at(f));
    EXPECT_EQ(a.crack_set().connected_to_wellbore(e), b.crack_set().connected_to_wellbore(f));
    const auto& pa = a.state().points(e);
    const auto& pb = b.state().points(f);
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t q = 0; q < pa.size(); ++q) {
      EXPECT_EQ(pa[q].damage, pb[q].damage);
      EXPECT_EQ(pa[q].jump, pb[q].jump);
      EXPECT_EQ(pa[q].time, pb[q].time);
      EXPECT_EQ(pa[q].dissipated, pb[q].dissipated);
    }
  }
  EXPECT_EQ(a.state().dissipated_energy(), b.state().dissipated_energy());
  EXPECT_EQ(a.state().fluid_work(), b.state().fluid_work());
  const auto ea = ga.events(), eb = gb.events();
  ASSERT_EQ(ea.size(), eb.size());
  for (std::size_t k = 0; k < ea.size(); ++k) {
    EXPECT_EQ(a_to_b_vertex[static_cast<std::size_t>(ea[k].vertex)], eb[k].vertex);
    EXPECT_EQ(a_to_b_edge[static_cast<std::size_t>(ea[k].edge)], eb[k].edge);
    EXPECT_EQ(ea[k].time, eb[k].time);
  }
  EXPECT_EQ(ga.deferred(), gb.deferred());
  for (std::size_t v = 0; v < a_to_b_vertex.size(); ++v) {
    if (a_to_b_vertex[v] < 0) continue;
    EXPECT_EQ(ga.arrival(static_cast<int>(v)).time, gb.arrival(a_to_b_vertex[v]).time);
    EXPECT_EQ(ga.arrival(static_cast<int>(v)).forward.has_value(), gb.arrival(a_to_b_vertex[v]).forward.has_value());
  }
}

}  // namespace

TEST(CrackTransfer, CracksGoToTheWorkingMeshAndBackUnchanged) {
  const Grown grown;
  ASSERT_GE(grown.cracks.crack_set().crack_count(), 6u);  // 4 perforation edges at least, and the new cracks
  const mesh::Mesh& d = default_mesh();
  const mesh::AdaptiveMesh& w = working();
  const std::vector<int> working_vertex = inverse(w.default_vertex, d.vertex_count());
  const std::vector<int> working_edge = inverse(w.default_edge, d.edge_count());

  const CarriedCracks carried =
      carry_cracks(grown.cracks, grown.growth, identity(d.vertex_count()), identity(d.edge_count()));
  CrackInterface on_w(w.mesh, DamageModel{}, Loading{}, std::vector<double>(w.mesh.vertex_count(), 3e6));
  CrackGrowth growth_w(on_w);
  restore_cracks(carried, on_w, growth_w, working_vertex, working_edge);
  expect_same_cracks(grown.cracks, grown.growth, working_vertex, working_edge, on_w, growth_w);

  // And back onto a fresh default-mesh interface.
  const CarriedCracks back = carry_cracks(on_w, growth_w, w.default_vertex, w.default_edge);
  CrackInterface on_d(d, DamageModel{}, Loading{}, std::vector<double>(d.vertex_count(), 3e6));
  CrackGrowth growth_d(on_d);
  restore_cracks(back, on_d, growth_d, identity(d.vertex_count()), identity(d.edge_count()));
  expect_same_cracks(grown.cracks, grown.growth, identity(d.vertex_count()), identity(d.edge_count()), on_d, growth_d);
}

TEST(CrackTransfer, RefusesCracksTheTargetDoesNotHaveOrRunsTheOtherWay) {
  const Grown grown;
  const mesh::Mesh& d = default_mesh();
  std::vector<int> edges = identity(d.edge_count());
  const int crack = grown.cracks.crack_set().crack_edges().back();
  edges[static_cast<std::size_t>(crack)] = -1;
  EXPECT_THROW(carry_cracks(grown.cracks, grown.growth, identity(d.vertex_count()), edges), std::invalid_argument);

  const CarriedCracks carried =
      carry_cracks(grown.cracks, grown.growth, identity(d.vertex_count()), identity(d.edge_count()));
  CrackInterface target(d, DamageModel{}, Loading{}, std::vector<double>(d.vertex_count(), 3e6));
  CrackGrowth growth(target);
  // Every crack edge sent to another edge of the mesh: its vertices do not match.
  std::vector<int> shifted = identity(d.edge_count());
  for (int e : grown.cracks.crack_set().crack_edges())
    if (!grown.cracks.crack_set().is_perforation(e))
      shifted[static_cast<std::size_t>(e)] = (e + 1) % static_cast<int>(d.edge_count());
  EXPECT_THROW(restore_cracks(carried, target, growth, identity(d.vertex_count()), shifted), std::invalid_argument);
}
