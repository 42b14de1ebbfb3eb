#include "sdgfrac/mesh/mesh_output.hpp"

#include <numbers>

#include "sdgfrac/io/xdmf.hpp"

namespace sdgfrac::mesh {

void write_mesh(io::Hdf5File& file, const Mesh& mesh) {
  const std::size_t nv = mesh.vertex_count(), nt = mesh.triangle_count(), ne = mesh.edge_count();
  std::vector<double> xy;
  xy.reserve(2 * nv);
  for (const Point& p : mesh.vertices) xy.insert(xy.end(), {p.x(), p.y()});
  std::vector<std::int32_t> tri;
  tri.reserve(3 * nt);
  for (const auto& t : mesh.triangles) tri.insert(tri.end(), t.begin(), t.end());
  std::vector<std::int32_t> ev, tags, perf;
  for (const Edge& e : mesh.edges) {
    ev.insert(ev.end(), {e.vertices[0], e.vertices[1]});
    tags.push_back(static_cast<std::int32_t>(e.tag));
    perf.push_back(e.perforation);
  }
  std::vector<std::int32_t> vtags(mesh.vertex_tags.begin(), mesh.vertex_tags.end());
  std::vector<double> angle(nt);
  for (std::size_t t = 0; t < nt; ++t)
    angle[t] = triangle_min_angle(mesh, static_cast<int>(t)) * 180 / std::numbers::pi;
  std::vector<std::int32_t> tips(mesh.perforation_tips.begin(), mesh.perforation_tips.end());
  std::vector<std::int32_t> roots(mesh.perforation_roots.begin(), mesh.perforation_roots.end());

  file.write("/mesh/vertices", std::span<const double>(xy), {nv, 2});
  file.write("/mesh/triangles", std::span<const std::int32_t>(tri), {nt, 3});
  file.write("/mesh/edge_vertices", std::span<const std::int32_t>(ev), {ne, 2});
  file.write("/mesh/edge_tags", std::span<const std::int32_t>(tags), {ne});
  file.write("/mesh/edge_perforation", std::span<const std::int32_t>(perf), {ne});
  file.write("/mesh/vertex_tags", std::span<const std::int32_t>(vtags), {nv});
  file.write("/mesh/patch_area", std::span<const double>(mesh.patch_area), {nv});
  file.write("/mesh/triangle_min_angle", std::span<const double>(angle), {nt});
  file.write("/mesh/perforation_tips", std::span<const std::int32_t>(tips), {tips.size()});
  file.write("/mesh/perforation_roots", std::span<const std::int32_t>(roots), {roots.size()});
  file.write_attribute("/mesh", "edge_tag_names", "0 interior, 1 outer_boundary, 2 wellbore_wall, 3 perforation");
}

Mesh read_mesh(const io::Hdf5File& file) {
  Mesh mesh;
  std::vector<std::size_t> dims;
  auto xy = file.read_doubles("/mesh/vertices", &dims);
  for (std::size_t v = 0; v < dims[0]; ++v) mesh.vertices.emplace_back(xy[2 * v], xy[2 * v + 1]);
  auto tri = file.read_int32("/mesh/triangles", &dims);
  for (std::size_t t = 0; t < dims[0]; ++t) mesh.triangles.push_back({tri[3 * t], tri[3 * t + 1], tri[3 * t + 2]});
  auto ev = file.read_int32("/mesh/edge_vertices", &dims);
  auto tags = file.read_int32("/mesh/edge_tags");
  auto perf = file.read_int32("/mesh/edge_perforation");
  std::vector<TaggedEdge> tagged;
  for (std::size_t e = 0; e < tags.size(); ++e)
    if (tags[e] != static_cast<std::int32_t>(EdgeTag::interior) &&
        tags[e] != static_cast<std::int32_t>(EdgeTag::outer_boundary))
      tagged.push_back({ev[2 * e], ev[2 * e + 1], static_cast<EdgeTag>(tags[e]), perf[e]});
  build_topology(mesh, tagged);
  auto vtags = file.read_int32("/mesh/vertex_tags");
  for (std::size_t v = 0; v < vtags.size(); ++v) mesh.vertex_tags[v] = static_cast<std::uint32_t>(vtags[v]);
  for (auto v : file.read_int32("/mesh/perforation_tips")) mesh.perforation_tips.push_back(v);
  for (auto v : file.read_int32("/mesh/perforation_roots")) mesh.perforation_roots.push_back(v);
  return mesh;
}

void write_mesh_files(const std::filesystem::path& h5_path, const Mesh& mesh) {
  {
    io::Hdf5File file(h5_path, io::Hdf5File::Mode::create_truncate);
    write_mesh(file, mesh);
  }
  const std::size_t nv = mesh.vertex_count(), nt = mesh.triangle_count(), ne = mesh.edge_count();
  io::XdmfGrid triangles{"mesh",
                         "Triangle",
                         "/mesh/triangles",
                         nt,
                         "/mesh/vertices",
                         nv,
                         {{"patch_area", "Node", "/mesh/patch_area", {nv}, false},
                          {"vertex_tag", "Node", "/mesh/vertex_tags", {nv}, true},
                          {"min_angle_deg", "Cell", "/mesh/triangle_min_angle", {nt}, false}}};
  io::XdmfGrid edges{"edges",
                     "Polyline",
                     "/mesh/edge_vertices",
                     ne,
                     "/mesh/vertices",
                     nv,
                     {{"edge_tag", "Cell", "/mesh/edge_tags", {ne}, true},
                      {"perforation", "Cell", "/mesh/edge_perforation", {ne}, true}}};
  std::filesystem::path xdmf = h5_path;
  xdmf.replace_extension(".xdmf");
  io::write_xdmf(xdmf, h5_path, {triangles, edges});
}

}  // namespace sdgfrac::mesh
