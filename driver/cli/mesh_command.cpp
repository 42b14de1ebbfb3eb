// `sdgfrac mesh [SPEC.toml] [--set key=value ...] --out mesh.h5`: meshes the
// wellbore domain of the spec and writes mesh.h5 + mesh.xdmf.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>

#include "commands.hpp"
#include "sdgfrac/mesh/mesh_output.hpp"
#include "sdgfrac/spec/realisation_spec_io.hpp"

namespace sdgfrac::cli {

namespace {

struct MeshArguments {
  std::string spec;
  std::vector<std::string> overrides;
  std::string out = "mesh.h5";
};

int run_mesh(const MeshArguments& args) {
  RealisationSpec spec = spec::load_realisation_spec(args.spec, args.overrides);
  mesh::MeshOptions options = spec.mesh;
  options.perturbation_seed = spec.seeds.mesh;
  const mesh::Mesh m = mesh::make_wellbore_mesh(spec.geometry, options);

  std::filesystem::path out(args.out);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  mesh::write_mesh_files(out, m);

  double min_angle = 180, area = 0, shortest = 1e300, longest = 0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    min_angle = std::min(min_angle, mesh::triangle_min_angle(m, int(t)) * 180 / std::numbers::pi);
  for (double a : m.patch_area) area += a;
  for (const mesh::Edge& e : m.edges) {
    double len = (m.vertices[e.vertices[1]] - m.vertices[e.vertices[0]]).norm();
    shortest = std::min(shortest, len);
    longest = std::max(longest, len);
  }
  std::printf("mesh: %zu vertices, %zu triangles, %zu edges\n", m.vertex_count(), m.triangle_count(), m.edge_count());
  std::printf("      min angle %.2f deg, edge lengths %.4g .. %.4g m, area %.6f m^2\n", min_angle, shortest, longest,
              area);
  std::filesystem::path xdmf = out;
  xdmf.replace_extension(".xdmf");
  std::printf("wrote %s and %s (open the .xdmf in ParaView)\n", out.string().c_str(), xdmf.string().c_str());
  return 0;
}

}  // namespace

void register_mesh_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<MeshArguments>();
  CLI::App* cmd = app.add_subcommand("mesh", "Mesh the wellbore domain (paper Fig. 3) and write HDF5 + XDMF");
  cmd->add_option("spec", args->spec, "Spec file (TOML); defaults are the paper's problem")->check(CLI::ExistingFile);
  cmd->add_option("--set", args->overrides, "Override a key: --set mesh.h_min=5mm (repeatable)");
  cmd->add_option("--out", args->out, "Output HDF5 file (an .xdmf is written beside it)");
  cmd->callback([&action, args] { action = [args] { return run_mesh(*args); }; });
}

}  // namespace sdgfrac::cli
