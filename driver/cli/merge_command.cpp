// `sdgfrac merge OUT STORE...`: one store from the stores of one campaign
// (the shards of a job array), docs/cluster.md.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "sdgfrac/store/merge.hpp"

namespace sdgfrac::cli {

namespace {

struct MergeArguments {
  std::string out;
  std::vector<std::string> inputs;
};

int run_merge(const MergeArguments& args) {
  std::vector<std::filesystem::path> inputs(args.inputs.begin(), args.inputs.end());
  const auto s = store::merge_stores(args.out, inputs);
  std::cout << "merged " << s.stores << " store(s) into " << args.out << ": " << s.finished
            << " realisations finished, " << s.duplicates << " duplicate(s) kept once, " << s.queued << " not run"
            << (s.queued ? " (run `sdgfrac campaign SPEC --store " + args.out + "` to do them)" : std::string())
            << "\n";
  return 0;
}

}  // namespace

void register_merge_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<MergeArguments>();
  CLI::App* cmd =
      app.add_subcommand("merge", "Combine stores of one campaign (shards of a job array) into a new store");
  cmd->add_option("out", args->out, "New store directory")->required();
  cmd->add_option("stores", args->inputs, "Stores to combine (same spec)")->required();
  cmd->callback([&action, args] { action = [args] { return run_merge(*args); }; });
}

}  // namespace sdgfrac::cli
