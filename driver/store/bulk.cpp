#include "sdgfrac/store/bulk.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "sdgfrac/io/hdf5_file.hpp"
#include "sdgfrac/io/xdmf.hpp"
#include "sdgfrac/store/bulk_fields.hpp"

namespace sdgfrac::store {

namespace fs = std::filesystem;

std::string bulk_file_name(std::int64_t realisation_id) {
  return "bulk/realisation_" + std::to_string(realisation_id) + ".h5";
}

namespace {

bool growth_sizes_agree(const BulkData& b) {
  const std::size_t g = b.growth_edge.size();
  return b.growth_vertex.size() == g && b.growth_from_vertex.size() == g && b.growth_at_tip.size() == g &&
         b.growth_time.size() == g && b.growth_crack_angle.size() == g && b.growth_misalignment.size() == g &&
         b.growth_effective_stress.size() == g;
}

void check_sizes(const BulkData& b) {
  const std::size_t n = b.vertices.size() / 2, k = b.crack_edges.size() / 2;
  const bool ok = b.vertices.size() % 2 == 0 && b.triangles.size() % 3 == 0 && b.edge_vertices.size() % 2 == 0 &&
                  b.edge_tags.size() == b.edge_vertices.size() / 2 && (b.strength.empty() || b.strength.size() == n) &&
                  b.crack_edges.size() % 2 == 0 && b.crack_damage.size() == k && b.crack_opening.size() == k &&
                  (b.crack_damaged_at.empty() || b.crack_damaged_at.size() == k) && b.crack_perforation.size() == k &&
                  b.energy_input_work.size() == b.energy_time.size() &&
                  b.energy_kinetic.size() == b.energy_time.size() && b.energy_strain.size() == b.energy_time.size() &&
                  b.energy_dissipated.size() == b.energy_time.size() && growth_sizes_agree(b) &&
                  b.jump_limit.size() == b.jump_time.size() && b.jump_landing.size() == b.jump_time.size();
  if (!ok) throw std::runtime_error("bulk data: inconsistent array sizes");
  check_field_sizes(b);
}

std::string write_bulk_files(const fs::path& store_dir, std::int64_t realisation_id, int design_point_id,
                             const BulkData& b);

}  // namespace

std::string xdmf_text(const std::string& h5, const BulkData& b) {
  const std::size_t n = b.vertices.size() / 2, m = b.triangles.size() / 3, e = b.edge_vertices.size() / 2,
                    k = b.crack_edges.size() / 2;
  std::vector<io::XdmfGrid> grids;
  io::XdmfGrid mesh{"mesh", "Triangle", "/mesh/triangles", m, "/mesh/vertices", n, {}};
  if (!b.strength.empty()) mesh.attributes.push_back({"strength", "Node", "/strength", {n}, false});
  grids.push_back(mesh);
  if (e > 0)
    grids.push_back({"edges",
                     "Polyline",
                     "/mesh/edge_vertices",
                     e,
                     "/mesh/vertices",
                     n,
                     {{"edge_tag", "Cell", "/mesh/edge_tags", {e}, true}}});
  if (k > 0) {
    io::XdmfGrid cracks{"cracks",
                        "Polyline",
                        "/cracks/edges",
                        k,
                        "/mesh/vertices",
                        n,
                        {{"damage", "Cell", "/cracks/damage", {k}, false},
                         {"opening", "Cell", "/cracks/opening", {k}, false},
                         {"perforation", "Cell", "/cracks/perforation", {k}, true}}};
    if (b.crack_damaged_at.size() == k)
      cracks.attributes.push_back({"damaged_at", "Cell", "/cracks/damaged_at", {k}, false});
    grids.push_back(cracks);
  }
  return io::xdmf_text(h5, grids, field_series(b));
}

std::string write_bulk(const fs::path& store_dir, std::int64_t realisation_id, int design_point_id, const BulkData& b) {
  check_sizes(b);
  try {
    return write_bulk_files(store_dir, realisation_id, design_point_id, b);
  } catch (const std::exception& e) {
    // A full disk or another write error: no partial file is left behind,
    // and the message says why (the realisation stays 'running': redone on resume).
    std::error_code ignored;
    const fs::path h5 = store_dir / bulk_file_name(realisation_id);
    fs::remove(fs::path(h5.string() + ".partial"), ignored);
    fs::remove(h5.parent_path() / (h5.stem().string() + ".xdmf.partial"), ignored);
    const std::string space = fs::space(store_dir, ignored).available < (1u << 20) ? " (the disk is full)" : "";
    throw std::runtime_error("cannot write the bulk file of realisation " + std::to_string(realisation_id) + " in " +
                             (store_dir / "bulk").string() + space + ": " + e.what());
  }
}

namespace {

std::string write_bulk_files(const fs::path& store_dir, std::int64_t realisation_id, int design_point_id,
                             const BulkData& b) {
  const std::string rel = bulk_file_name(realisation_id);
  const fs::path final_path = store_dir / rel;
  fs::create_directories(final_path.parent_path());
  const fs::path tmp = fs::path(final_path.string() + ".partial");
  {
    io::Hdf5File f(tmp, io::Hdf5File::Mode::create_truncate);
    const std::size_t n = b.vertices.size() / 2, m = b.triangles.size() / 3, e = b.edge_vertices.size() / 2,
                      k = b.crack_edges.size() / 2, t = b.energy_time.size();
    f.write("/mesh/vertices", std::span<const double>(b.vertices), {n, 2});
    f.write("/mesh/triangles", std::span<const std::int32_t>(b.triangles), {m, 3});
    f.write("/mesh/edge_vertices", std::span<const std::int32_t>(b.edge_vertices), {e, 2});
    f.write("/mesh/edge_tags", std::span<const std::int32_t>(b.edge_tags), {e});
    f.write("/strength", std::span<const double>(b.strength), {b.strength.size()});
    f.write("/cracks/edges", std::span<const std::int32_t>(b.crack_edges), {k, 2});
    f.write("/cracks/damage", std::span<const double>(b.crack_damage), {k});
    f.write("/cracks/opening", std::span<const double>(b.crack_opening), {k});
    if (b.crack_damaged_at.size() == k && k > 0)
      f.write("/cracks/damaged_at", std::span<const double>(b.crack_damaged_at), {k});
    f.write("/cracks/perforation", std::span<const std::int32_t>(b.crack_perforation), {k});
    f.write("/energy/time", std::span<const double>(b.energy_time), {t});
    f.write("/energy/input_work", std::span<const double>(b.energy_input_work), {t});
    f.write("/energy/kinetic", std::span<const double>(b.energy_kinetic), {t});
    f.write("/energy/strain", std::span<const double>(b.energy_strain), {t});
    f.write("/energy/dissipated", std::span<const double>(b.energy_dissipated), {t});
    const std::size_t g = b.growth_edge.size();
    f.write("/growth/edge", std::span<const std::int32_t>(b.growth_edge), {g});
    f.write("/growth/vertex", std::span<const std::int32_t>(b.growth_vertex), {g});
    f.write("/growth/from_vertex", std::span<const std::int32_t>(b.growth_from_vertex), {g});
    f.write("/growth/at_tip", std::span<const std::int32_t>(b.growth_at_tip), {g});
    f.write("/growth/time", std::span<const double>(b.growth_time), {g});
    f.write("/growth/crack_angle", std::span<const double>(b.growth_crack_angle), {g});
    f.write("/growth/misalignment", std::span<const double>(b.growth_misalignment), {g});
    f.write("/growth/effective_stress", std::span<const double>(b.growth_effective_stress), {g});
    if (const std::size_t j = b.jump_time.size(); j > 0) {
      f.write("/quiet_jump/time", std::span<const double>(b.jump_time), {j});
      f.write("/quiet_jump/limit", std::span<const std::int32_t>(b.jump_limit), {j});
      f.write("/quiet_jump/landing", std::span<const double>(b.jump_landing), {j});
    }
    write_fields(f, b);
    f.write_attribute("/", "realisation_id", static_cast<double>(realisation_id));
    f.write_attribute("/", "design_point_id", static_cast<double>(design_point_id));
  }
  fs::rename(tmp, final_path);
  const std::string h5_name = final_path.filename().string();
  const fs::path xdmf = final_path.parent_path() / (final_path.stem().string() + ".xdmf");
  const fs::path xdmf_tmp = fs::path(xdmf.string() + ".partial");
  {
    std::ofstream out(xdmf_tmp);
    out << xdmf_text(h5_name, b);
    out.close();
    if (!out) throw std::runtime_error("cannot write " + xdmf_tmp.string() + ": " + std::strerror(errno));
  }
  fs::rename(xdmf_tmp, xdmf);
  return rel;
}

}  // namespace

}  // namespace sdgfrac::store
