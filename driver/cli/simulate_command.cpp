// `sdgfrac simulate [SPEC.toml] [--set key=value ...] [--out DIR] [--json]`:
// one realisation; prints the metrics of docs/design.md, "Metrics" (one JSON object with
// --json) and writes its bulk data (mesh, strength field, crack network,
// energy history) as HDF5 + XDMF under DIR.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "sdgfrac/engine/realisation.hpp"
#include "sdgfrac/spec/realisation_spec_io.hpp"
#include "sdgfrac/store/bulk.hpp"

namespace sdgfrac::cli {

namespace {

struct SimulateArguments {
  std::string spec;
  std::vector<std::string> overrides;
  std::string out;
  bool json = false;
  bool quiet = false;
};

std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

std::string metrics_json(const Metrics& m, const EnergyAudit& audit) {
  std::string out = "{";
  for (const auto& [name, value] : named_metrics(m)) out += "\"" + name + "\": " + json_number(value) + ", ";
  if (audit.computed)
    out += "\"energy_audit\": {\"numerical_dissipation\": " + json_number(audit.numerical_dissipation) +
           ", \"inflow_dissipation\": " + json_number(audit.inflow_dissipation) +
           ", \"crack_facet_dissipation\": " + json_number(audit.crack_facet_dissipation) +
           ", \"interface_work\": " + json_number(audit.interface_work) +
           ", \"closure\": " + json_number(audit.closure) +
           ", \"interface_bookkeeping\": " + json_number(audit.interface_bookkeeping) + "}, ";
  out += "\"perforations\": [";
  for (std::size_t k = 0; k < m.perforations.size(); ++k) {
    const PerforationMetrics& p = m.perforations[k];
    out += std::string(k ? ", " : "") + "{\"index\": " + std::to_string(p.index) +
           ", \"active\": " + (p.active ? "true" : "false") +
           ", \"fracture_length\": " + json_number(p.fracture_length) +
           ", \"radial_reach\": " + json_number(p.radial_reach) +
           ", \"activation_time\": " + json_number(p.activation_time) + "}";
  }
  return out + "]}";
}

/// Progress on stderr: simulated time and tents.
struct ProgressLine : Observer {
  bool enabled = true;
  void progress(double simulated_time, std::int64_t tents) override {
    if (enabled)
      std::fprintf(stderr, "\rsimulate: t = %.4g s, %lld tents", simulated_time, static_cast<long long>(tents));
  }
};

int run_simulate(const SimulateArguments& args) {
  RealisationSpec spec = spec::load_realisation_spec(args.spec, args.overrides);
  ProgressLine progress;
  progress.enabled = !args.quiet;
  RealisationResult result = run_realisation(spec, &progress);
  if (!args.quiet) std::fprintf(stderr, "\n");

  std::string bulk;
  if (!args.out.empty()) {
    std::filesystem::create_directories(args.out);
    bulk = store::write_bulk(args.out, 0, 0, store::bulk_from_result(result));
  }
  if (args.json) {
    std::cout << metrics_json(result.metrics, result.energy_audit) << "\n";
    return 0;
  }
  std::printf("realisation: %lld triangles, %lld tents, %lld tetrahedra, %.3g s simulated in %.3g s\n",
              static_cast<long long>(result.metrics.triangles), static_cast<long long>(result.metrics.tents),
              static_cast<long long>(result.metrics.tetrahedra), result.metrics.simulated_time,
              result.metrics.wall_time);
  for (const auto& [name, value] : named_metrics(result.metrics)) std::printf("  %-24s %.6g\n", name.c_str(), value);
  for (const PerforationMetrics& p : result.metrics.perforations) {
    char activated[64] = "";
    if (std::isfinite(p.activation_time))
      std::snprintf(activated, sizeof activated, ", activated at %.2f us", 1e6 * p.activation_time);
    std::printf("  perforation %d: %s, length %.4g m, reach %.4g m%s\n", p.index, p.active ? "active" : "inactive",
                p.fracture_length, p.radial_reach, activated);
  }
  if (const EnergyAudit& a = result.energy_audit; a.computed) {
    const double w = result.metrics.input_work;
    std::printf(
        "  energy audit [J/m]: numerical dissipation %.6g (%.3g %% of the input work; inflow faces %.6g,\n"
        "    crack facets %.6g), interface work %.6g, interface bookkeeping %.3g (%.3g %%), closure %.3g (%.2g %%)\n",
        a.numerical_dissipation, 100 * a.numerical_dissipation / w, a.inflow_dissipation, a.crack_facet_dissipation,
        a.interface_work, a.interface_bookkeeping, 100 * a.interface_bookkeeping / w, a.closure, 100 * a.closure / w);
  }
  if (!bulk.empty()) std::printf("wrote %s (and .xdmf beside it)\n", (std::filesystem::path(args.out) / bulk).c_str());
  return 0;
}

}  // namespace

void register_simulate_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<SimulateArguments>();
  CLI::App* cmd = app.add_subcommand("simulate", "Run one realisation and print its metrics");
  cmd->add_option("spec", args->spec, "Spec file (TOML); defaults are the paper's problem")->check(CLI::ExistingFile);
  cmd->add_option("--set", args->overrides, "Override a key: --set loading.ramp_time=10us (repeatable)");
  cmd->add_option("--out", args->out, "Directory for the bulk data (HDF5 + XDMF)");
  cmd->add_flag("--json", args->json, "Print the metrics as one JSON object on stdout");
  cmd->add_flag("--quiet", args->quiet, "No progress line");
  cmd->callback([&action, args] { action = [args] { return run_simulate(*args); }; });
}

}  // namespace sdgfrac::cli
