// Field snapshots in the bulk HDF5 file and their XDMF time series (see bulk_fields.hpp).
#include "sdgfrac/store/bulk_fields.hpp"

#include <stdexcept>
#include <string>

namespace sdgfrac::store {

namespace {

struct FieldName {
  const char* name;
  std::vector<double> sdg::PointFields::*values;
  std::size_t columns;
};

constexpr FieldName field_names[] = {
    {"velocity", &sdg::PointFields::velocity, 2},
    {"strain", &sdg::PointFields::strain, 3},
    {"stress", &sdg::PointFields::stress, 3},
    {"strain_energy_density", &sdg::PointFields::strain_energy_density, 1},
    {"kinetic_energy_density", &sdg::PointFields::kinetic_energy_density, 1},
};

std::vector<std::size_t> dims(std::size_t rows, std::size_t columns) {
  return columns == 1 ? std::vector<std::size_t>{rows} : std::vector<std::size_t>{rows, columns};
}

bool sizes_agree(const sdg::PointFields& f, std::size_t rows) {
  for (const FieldName& n : field_names)
    if ((f.*n.values).size() != rows * n.columns) return false;
  return true;
}

std::string group(std::size_t k) { return "/fields/" + std::to_string(k); }

/// XDMF attributes of one point set of snapshot k ("cell", "corner" or "vertex").
void add_attributes(io::XdmfGrid& grid, std::size_t k, const std::string& points, const std::string& center,
                    std::size_t rows) {
  for (const FieldName& n : field_names)
    grid.attributes.push_back(
        {points + "_" + n.name, center, group(k) + "/" + points + "/" + n.name, dims(rows, n.columns)});
}

}  // namespace

void check_field_sizes(const BulkData& b) {
  const std::size_t n = b.vertices.size() / 2, m = b.triangles.size() / 3;
  for (const FieldSnapshot& s : b.fields) {
    const std::size_t k = s.crack_edges.size();
    if (!sizes_agree(s.fields.cell, m) || !sizes_agree(s.fields.corner, 3 * m) || !sizes_agree(s.fields.vertex, n) ||
        s.crack_damage.size() != k || s.crack_opening.size() != k)
      throw std::runtime_error("bulk data: field snapshot at t = " + std::to_string(s.time) +
                               " does not match the mesh");
  }
}

void write_fields(io::Hdf5File& f, const BulkData& b) {
  if (b.fields.empty()) return;
  const std::size_t m = b.triangles.size() / 3;
  // The corner mesh: every triangle with its own three points (row 3 t + i = vertex i of t).
  std::vector<double> corner_xy;
  std::vector<std::int32_t> corner_triangles;
  corner_xy.reserve(6 * m);
  corner_triangles.reserve(3 * m);
  for (std::size_t t = 0; t < m; ++t)
    for (std::size_t i = 0; i < 3; ++i) {
      const std::size_t v = static_cast<std::size_t>(b.triangles[3 * t + i]);
      corner_xy.insert(corner_xy.end(), {b.vertices[2 * v], b.vertices[2 * v + 1]});
      corner_triangles.push_back(static_cast<std::int32_t>(3 * t + i));
    }
  f.write("/mesh/corner_vertices", std::span<const double>(corner_xy), {3 * m, 2});
  f.write("/mesh/corner_triangles", std::span<const std::int32_t>(corner_triangles), {m, 3});
  std::vector<double> times;
  for (std::size_t k = 0; k < b.fields.size(); ++k) {
    const FieldSnapshot& s = b.fields[k];
    times.push_back(s.time);
    const std::pair<const char*, const sdg::PointFields*> sets[] = {
        {"cell", &s.fields.cell}, {"corner", &s.fields.corner}, {"vertex", &s.fields.vertex}};
    for (const auto& [points, fields] : sets)
      for (const FieldName& n : field_names) {
        const std::vector<double>& values = fields->*n.values;
        f.write(group(k) + "/" + points + "/" + n.name, std::span<const double>(values),
                dims(values.size() / n.columns, n.columns));
      }
    std::vector<std::int32_t> edges;
    for (const auto& e : s.crack_edges) edges.insert(edges.end(), {e[0], e[1]});
    const std::size_t cracks = s.crack_edges.size();
    f.write(group(k) + "/cracks/edges", std::span<const std::int32_t>(edges), {cracks, 2});
    f.write(group(k) + "/cracks/damage", std::span<const double>(s.crack_damage), {cracks});
    f.write(group(k) + "/cracks/opening", std::span<const double>(s.crack_opening), {cracks});
    f.write_attribute(group(k), "time", s.time);
  }
  f.write("/fields/time", std::span<const double>(times), {times.size()});
}

std::vector<io::XdmfSeries> field_series(const BulkData& b) {
  const std::size_t n = b.vertices.size() / 2, m = b.triangles.size() / 3;
  io::XdmfSeries front{"front", {}}, corners{"corners", {}}, cracks{"front_cracks", {}};
  for (std::size_t k = 0; k < b.fields.size(); ++k) {
    const FieldSnapshot& s = b.fields[k];
    const std::string name = std::string("_").append(std::to_string(k));
    io::XdmfGrid f{"front" + name, "Triangle", "/mesh/triangles", m, "/mesh/vertices", n, {}, s.time};
    add_attributes(f, k, "cell", "Cell", m);
    add_attributes(f, k, "vertex", "Node", n);
    front.steps.push_back(f);
    io::XdmfGrid c{
        "corners" + name, "Triangle", "/mesh/corner_triangles", m, "/mesh/corner_vertices", 3 * m, {}, s.time};
    add_attributes(c, k, "corner", "Node", 3 * m);
    corners.steps.push_back(c);
    if (const std::size_t edges = s.crack_edges.size(); edges > 0)
      cracks.steps.push_back({"front_cracks" + name,
                              "Polyline",
                              group(k) + "/cracks/edges",
                              edges,
                              "/mesh/vertices",
                              n,
                              {{"damage", "Cell", group(k) + "/cracks/damage", {edges}, false},
                               {"opening", "Cell", group(k) + "/cracks/opening", {edges}, false}},
                              s.time});
  }
  return {front, corners, cracks};
}

}  // namespace sdgfrac::store
