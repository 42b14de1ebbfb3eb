// `sdgfrac export DIR --format csv [--out FILE]`: the store's realisations as
// one table (docs/store.md, "Export").
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "sdgfrac/analysis/csv_export.hpp"
#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/store/store.hpp"

namespace sdgfrac::cli {

namespace {

struct ExportArguments {
  std::string dir;
  std::string format = "csv";
  std::string out;
};

int run_export(const ExportArguments& args) {
  if (args.format != "csv") throw InputError("--format", "format", args.format, "unknown format (expected csv)");
  // The store's own checks (a store, not damaged) first: exit 2 like status.
  { const auto checked = store::Store::open_read_only(args.dir); }
  const auto snapshot = analysis::read_store(args.dir);
  if (args.out.empty() || args.out == "-") {
    analysis::write_csv(snapshot, std::cout);
    return 0;
  }
  std::ofstream out(args.out, std::ios::binary);
  if (!out) throw InputError("--out", "FILE", args.out, "cannot be written");
  analysis::write_csv(snapshot, out);
  out.close();
  if (!out) throw std::runtime_error("cannot write " + args.out);
  std::cerr << "wrote " << snapshot.realisations.size() << " realisations to " << args.out << "\n";
  return 0;
}

}  // namespace

void register_export_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<ExportArguments>();
  CLI::App* cmd =
      app.add_subcommand("export", "Write a store's realisations (factors, metrics, perforations) as a table");
  cmd->add_option("dir", args->dir, "Store directory")->required();
  cmd->add_option("--format", args->format, "Output format: csv (default)");
  cmd->add_option("--out", args->out, "Output file (default: standard output)");
  cmd->callback([&action, args] { action = [args] { return run_export(*args); }; });
}

}  // namespace sdgfrac::cli
