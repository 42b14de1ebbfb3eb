// The mesh policy of an h-adaptive run (adaptive_refinement.hpp).
#include "sdgfrac/engine/adaptive_refinement.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include "sdgfrac/fracture/crack_growth.hpp"
#include "sdgfrac/fracture/nucleation.hpp"
#include "sdgfrac/statics/triangle_locator.hpp"

namespace sdgfrac {

namespace {

/// The perforation tips' circle (the wall's when there are no perforations).
double tips_radius(const mesh::WellboreGeometry& g) {
  return g.wellbore_radius + (g.perforation_count > 0 ? g.perforation_length : 0.0);
}

}  // namespace

AdaptiveRefinement::AdaptiveRefinement(const RealisationSpec& spec, const mesh::Mesh& default_mesh,
                                       std::vector<double> default_strength)
    : spec_(&spec), default_(&default_mesh), default_strength_(std::move(default_strength)) {
  region_ = mesh::fine_region(default_mesh, tips_radius(spec.geometry), {}, spec.numerics.adaptive_band, 0);
  working_ = std::make_shared<const mesh::AdaptiveMesh>(
      mesh::make_adaptive_mesh(default_mesh, region_, spec.geometry, spec.mesh, {.rate = spec.numerics.adaptive_rate}));
  index_working_mesh();
}

std::vector<double> AdaptiveRefinement::working_strength() const {
  std::vector<double> s(working_->mesh.vertex_count(), std::numeric_limits<double>::infinity());
  for (std::size_t v = 0; v < s.size(); ++v)
    if (const int d = working_->default_vertex[v]; d >= 0) s[v] = default_strength_[static_cast<std::size_t>(d)];
  return s;
}

bool AdaptiveRefinement::allowed_crack(int working_edge) const {
  const mesh::Mesh& w = working_->mesh;
  if (working_->default_edge[static_cast<std::size_t>(working_edge)] < 0) return false;
  for (int v : w.edges[static_cast<std::size_t>(working_edge)].vertices)
    if (!surrounded_[static_cast<std::size_t>(v)]) return false;
  return true;
}

std::vector<char> AdaptiveRefinement::needed(const fracture::CrackSet& cracks,
                                             const std::vector<int>& indicated) const {
  const mesh::Mesh& w = working_->mesh;
  const mesh::Mesh& d = *default_;
  std::vector<int> vertices = indicated;
  auto nearest_default = [&d](const mesh::Point& x) {
    std::size_t best = 0;
    for (std::size_t v = 1; v < d.vertex_count(); ++v)
      if ((d.vertices[v] - x).squaredNorm() < (d.vertices[best] - x).squaredNorm()) best = v;
    return static_cast<int>(best);
  };
  for (int e : cracks.crack_edges()) {
    if (cracks.is_perforation(e)) continue;
    for (int v : w.edges[static_cast<std::size_t>(e)].vertices) {
      const int dv = working_->default_vertex[static_cast<std::size_t>(v)];
      vertices.push_back(dv >= 0 ? dv : nearest_default(w.vertices[static_cast<std::size_t>(v)]));
    }
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  // Rings around the crack and indicated vertices; the tips' circle and its band are in region_ from the start.
  std::vector<char> region = mesh::fine_region(d, 0.0, vertices, 0.0, spec_->numerics.adaptive_rings);
  for (std::size_t t = 0; t < region.size(); ++t) region[t] = static_cast<char>(region[t] || region_[t]);
  return region;
}

std::vector<int> AdaptiveRefinement::indicated(const sdg::FrontSolution& front,
                                               const fracture::ShearCriterion& criterion) const {
  std::vector<int> out;
  const double margin = spec_->numerics.adaptive_margin;
  for (const Probe& p : probes_) {
    const sdg::State q = front.evaluate(p.triangle, p.barycentric);
    Eigen::Matrix2d sigma;
    sigma << q[0], q[2], q[2], q[1];
    const double strength = margin * default_strength_[static_cast<std::size_t>(p.vertex)];
    if (!fracture::crack_requests(sigma, criterion, strength).empty()) out.push_back(p.vertex);
  }
  // The working mesh's default vertices on the region's edge: their star is partly coarse.
  const mesh::Mesh& w = working_->mesh;
  for (std::size_t v = 0; v < w.vertex_count(); ++v) {
    const int d = working_->default_vertex[v];
    if (d < 0 || surrounded_[v] || (w.vertex_tags[v] & mesh::vertex_outer_boundary)) continue;
    const double strength = margin * default_strength_[static_cast<std::size_t>(d)];
    if (!fracture::crack_requests(fracture::vertex_stress(w, front, static_cast<int>(v)), criterion, strength).empty())
      out.push_back(d);
  }
  return out;
}

bool AdaptiveRefinement::refine(std::vector<char> region) {
  if (region == region_) return false;
  region_ = std::move(region);
  working_ = std::make_shared<const mesh::AdaptiveMesh>(mesh::make_adaptive_mesh(
      *default_, region_, spec_->geometry, spec_->mesh, {.rate = spec_->numerics.adaptive_rate}));
  index_working_mesh();
  ++remeshes_;
  return true;
}

void AdaptiveRefinement::index_working_mesh() {
  const mesh::Mesh& w = working_->mesh;
  const mesh::Mesh& d = *default_;
  working_vertex_.assign(d.vertex_count(), -1);
  working_edge_.assign(d.edge_count(), -1);
  for (std::size_t v = 0; v < w.vertex_count(); ++v)
    if (const int dv = working_->default_vertex[v]; dv >= 0)
      working_vertex_[static_cast<std::size_t>(dv)] = static_cast<int>(v);
  for (std::size_t e = 0; e < w.edge_count(); ++e)
    if (const int de = working_->default_edge[e]; de >= 0)
      working_edge_[static_cast<std::size_t>(de)] = static_cast<int>(e);
  // Surrounded: a default vertex whose whole default star is there, unsplit.
  surrounded_.assign(w.vertex_count(), 0);
  for (std::size_t v = 0; v < w.vertex_count(); ++v) {
    const int dv = working_->default_vertex[v];
    if (dv < 0) continue;
    const int w_star = w.vertex_triangle_offset[v + 1] - w.vertex_triangle_offset[v];
    const int d_star = d.vertex_triangle_offset[static_cast<std::size_t>(dv) + 1] -
                       d.vertex_triangle_offset[static_cast<std::size_t>(dv)];
    bool whole = w_star == d_star;
    for (int i = w.vertex_triangle_offset[v]; whole && i < w.vertex_triangle_offset[v + 1]; ++i)
      whole =
          working_->default_triangle[static_cast<std::size_t>(w.vertex_triangles[static_cast<std::size_t>(i)])] >= 0;
    surrounded_[v] = whole ? 1 : 0;
  }
  // Probes of the indicator: the default vertices the working mesh does not have, located in it.
  probes_.clear();
  const statics::TriangleLocator locator(w);
  for (std::size_t v = 0; v < d.vertex_count(); ++v) {
    if (working_vertex_[v] >= 0 || (d.vertex_tags[v] & mesh::vertex_outer_boundary)) continue;
    const statics::MeshLocation at = locator.locate(d.vertices[v]);
    if (at.triangle >= 0) probes_.push_back({static_cast<int>(v), at.triangle, at.barycentric});
  }
}

}  // namespace sdgfrac
