// Internal degrees of freedom of a subassembly from its liaisons' joints
// (concepts §4): stack each liaison's constraints on the relative twist of
// its two parts into one matrix over all parts' twists; dof = nullity - 6.
#pragma once

#include "core/model/PartSet.hpp"
#include "core/model/Product.hpp"

namespace asmplan {

// s must be non-empty and connected through liaisons inside s; a single part has 0.
int internalDof(const Product& p, const PartSet& s);

}  // namespace asmplan
