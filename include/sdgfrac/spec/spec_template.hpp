#pragma once
// `sdgfrac spec`: a realisation spec as commented TOML, generated from the
// key registry (realisation_spec_io.hpp): every key with its meaning, unit,
// accepted units or choices, and value. Parsing the text back gives the spec
// it was made from.
#include <string>

#include "sdgfrac/common/units.hpp"
#include "sdgfrac/engine/realisation_spec.hpp"

namespace sdgfrac::spec {

/// The SI unit a bare number of dimension d is read in ("s", "Pa", "-").
const char* si_unit(Dimension d);

/// Every key of `spec` in schema order, one table per section, each key
/// preceded by a comment line "meaning [unit; also ...] (default: ...)".
/// `defaults` gives the default shown in the comments.
std::string commented_toml(const RealisationSpec& spec, const RealisationSpec& defaults = RealisationSpec{});

}  // namespace sdgfrac::spec
