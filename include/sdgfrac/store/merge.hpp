#pragma once
// `sdgfrac merge OUT STORE...` (docs/cluster.md): combines stores of one
// campaign (the shards of a job array, or any stores of the same spec) into
// a new store OUT, as if one `sdgfrac campaign` had run everything they
// finished. Refused (InputError, nothing written) when the spec hashes
// differ, OUT is not new, or one realisation finished differently in two
// stores (a conflict); the same result twice is a duplicate, kept once.
#include <filesystem>
#include <vector>

namespace sdgfrac::store {

struct MergeSummary {
  int stores = 0;
  int finished = 0;    ///< realisations done or failed in OUT
  int duplicates = 0;  ///< identical results found in more than one store
  int queued = 0;      ///< realisations no store finished (run `sdgfrac campaign SPEC --store OUT` to do them)
};

MergeSummary merge_stores(const std::filesystem::path& out, const std::vector<std::filesystem::path>& inputs);

}  // namespace sdgfrac::store
