// HDF5 + XDMF snapshots of flat fronts (see snapshot_writer.hpp).
#include "sdgfrac/sdg/snapshot_writer.hpp"

#include <string>

#include "sdgfrac/io/xdmf.hpp"
#include "sdgfrac/sdg/simplex_quadrature.hpp"

namespace sdgfrac::sdg {

SnapshotWriter::SnapshotWriter(const std::filesystem::path& h5_path, const mesh::Mesh& mesh)
    : file_(h5_path, io::Hdf5File::Mode::create_truncate),
      h5_path_(h5_path),
      vertices_(mesh.vertex_count()),
      triangles_(mesh.triangle_count()) {
  std::vector<double> xy;
  for (const auto& v : mesh.vertices) xy.insert(xy.end(), {v.x(), v.y()});
  std::vector<std::int32_t> tri;
  for (const auto& t : mesh.triangles) tri.insert(tri.end(), {t[0], t[1], t[2]});
  file_.write("/mesh/vertices", xy, {vertices_, 2});
  file_.write("/mesh/triangles", tri, {triangles_, 3});
}

void SnapshotWriter::flat_front(const ElastodynamicsRun& run, double t) {
  const std::string group = "/snapshots/" + std::to_string(times_.size());
  const std::vector<State> avg = run.cell_averages();
  std::vector<double> v, s, e(triangles_, 0.0);
  for (const State& q : avg) {
    v.insert(v.end(), {q[3], q[4]});
    s.insert(s.end(), {q[0], q[1], q[2]});
  }
  const SimplexQuadrature rule = triangle_quadrature(2 * run.order());
  for (std::size_t k = 0; k < triangles_; ++k)
    for (std::size_t q = 0; q < rule.points.size(); ++q)
      e[k] +=
          rule.weights[q] * run.medium().energy_density(run.evaluate(static_cast<int>(k), rule.points[q].head<3>()));
  file_.write(group + "/velocity", v, {triangles_, 2});
  file_.write(group + "/stress", s, {triangles_, 3});
  file_.write(group + "/energy_density", e, {triangles_});
  file_.write_attribute(group, "time", t);
  file_.flush();
  times_.push_back(t);
}

void SnapshotWriter::finish(const std::vector<EnergyRecord>& history) {
  std::vector<double> t, k, u, w;
  for (const EnergyRecord& r : history) {
    t.push_back(r.time);
    k.push_back(r.kinetic);
    u.push_back(r.strain);
    w.push_back(r.boundary_work);
  }
  file_.write("/energy/time", t, {t.size()});
  file_.write("/energy/kinetic", k, {k.size()});
  file_.write("/energy/strain", u, {u.size()});
  file_.write("/energy/boundary_work", w, {w.size()});
  file_.flush();
  std::vector<io::XdmfGrid> grids;
  for (std::size_t i = 0; i < times_.size(); ++i) {
    const std::string g = "/snapshots/" + std::to_string(i);
    io::XdmfGrid grid;
    grid.name = "front_" + std::to_string(i);
    grid.topology_dataset = "/mesh/triangles";
    grid.elements = triangles_;
    grid.geometry_dataset = "/mesh/vertices";
    grid.vertices = vertices_;
    grid.time = times_[i];
    grid.attributes = {{"velocity", "Cell", g + "/velocity", {triangles_, 2}},
                       {"stress", "Cell", g + "/stress", {triangles_, 3}},
                       {"energy_density", "Cell", g + "/energy_density", {triangles_}}};
    grids.push_back(grid);
  }
  std::filesystem::path xdmf = h5_path_;
  xdmf.replace_extension(".xdmf");
  io::write_xdmf(xdmf, h5_path_, grids);
}

}  // namespace sdgfrac::sdg
