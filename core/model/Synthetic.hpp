// Synthetic product families (every connected subassembly stable, every
// split feasible, unit weights): complete:N, chain:N, star:N and
// random:N:DEGREE:SEED. They are Products without geometry, so they are
// accepted wherever a product is.
#pragma once

#include <string>

#include "core/model/Product.hpp"

namespace asmplan {

// Throws InputError(source, spec, reason) for a malformed spec: `source`
// names where the spec came from (the command line passes its option).
Product syntheticProduct(const std::string& spec, const std::string& source = "synthetic");

}  // namespace asmplan
