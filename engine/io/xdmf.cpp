#include "sdgfrac/io/xdmf.hpp"

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sdgfrac::io {

namespace {

std::string dims_text(const std::vector<std::size_t>& dims) {
  std::string s;
  for (std::size_t d : dims) {
    if (!s.empty()) s += ' ';
    s += std::to_string(d);
  }
  return s;
}

std::string data_item(const std::string& file, const std::string& dataset, const std::vector<std::size_t>& dims,
                      bool integer) {
  std::ostringstream s;
  s << "<DataItem Dimensions=\"" << dims_text(dims) << "\" NumberType=\"" << (integer ? "Int" : "Float")
    << "\" Precision=\"" << (integer ? 4 : 8) << "\" Format=\"HDF\">" << file << ":" << dataset << "</DataItem>";
  return s.str();
}

std::string exact_number(double x) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  return std::string(buffer, end);
}

void write_grid(std::ostream& out, const std::string& file, const XdmfGrid& g, const std::string& indent) {
  const std::size_t nodes = g.topology == "Triangle" ? 3 : 2;
  out << indent << "<Grid Name=\"" << g.name << "\" GridType=\"Uniform\">\n";
  if (g.time >= 0) out << indent << "  <Time Value=\"" << exact_number(g.time) << "\"/>\n";
  out << indent << "  <Topology TopologyType=\"" << g.topology << "\" NumberOfElements=\"" << g.elements << "\"";
  if (g.topology == "Polyline") out << " NodesPerElement=\"2\"";
  out << ">\n" << indent << "    " << data_item(file, g.topology_dataset, {g.elements, nodes}, true) << "\n";
  out << indent << "  </Topology>\n";
  out << indent << "  <Geometry GeometryType=\"XY\">\n"
      << indent << "    " << data_item(file, g.geometry_dataset, {g.vertices, 2}, false) << "\n"
      << indent << "  </Geometry>\n";
  for (const XdmfAttribute& a : g.attributes) {
    std::string type = a.dims.size() == 1 ? "Scalar" : "Vector";
    if (a.dims.size() == 2 && a.dims[1] == 3) type = "Vector";
    out << indent << "  <Attribute Name=\"" << a.name << "\" AttributeType=\"" << type << "\" Center=\"" << a.center
        << "\">\n"
        << indent << "    " << data_item(file, a.dataset, a.dims, a.integer) << "\n"
        << indent << "  </Attribute>\n";
  }
  out << indent << "</Grid>\n";
}

}  // namespace

std::string xdmf_text(const std::string& file, const std::vector<XdmfGrid>& grids) {
  return xdmf_text(file, grids, std::vector<XdmfSeries>{});
}

std::string xdmf_text(const std::string& file, const std::vector<XdmfGrid>& grids,
                      const std::vector<XdmfSeries>& series) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
  bool any_time = false;
  for (const XdmfGrid& g : grids) {
    if (g.time >= 0) {
      any_time = true;
      continue;
    }
    write_grid(out, file, g, "    ");
  }
  if (any_time) {
    out << "    <Grid Name=\"series\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const XdmfGrid& g : grids)
      if (g.time >= 0) write_grid(out, file, g, "      ");
    out << "    </Grid>\n";
  }
  for (const XdmfSeries& ts : series) {
    if (ts.steps.empty()) continue;
    out << "    <Grid Name=\"" << ts.name << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const XdmfGrid& g : ts.steps) write_grid(out, file, g, "      ");
    out << "    </Grid>\n";
  }
  out << "  </Domain>\n</Xdmf>\n";
  return out.str();
}

void write_xdmf(const std::filesystem::path& xdmf_path, const std::filesystem::path& hdf5_file,
                const std::vector<XdmfGrid>& grids) {
  const std::string text = xdmf_text(hdf5_file.filename().string(), grids);
  // Write to a temporary name and rename, so a reader never sees half a file.
  std::filesystem::path tmp = xdmf_path;
  tmp += ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw std::runtime_error("cannot write " + xdmf_path.string());
    f << text;
    if (!f) throw std::runtime_error("cannot write " + xdmf_path.string());
  }
  std::filesystem::rename(tmp, xdmf_path);
}

}  // namespace sdgfrac::io
