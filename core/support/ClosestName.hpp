// "Did you mean": the known name nearest to a misspelt one, by edit
// distance (insertions, deletions, substitutions and swaps of two neighbours
// each count one), when it is near enough to be the likely intent.
#pragma once

#include <string>
#include <vector>

namespace asmplan {

// The edit distance between a and b, case ignored.
int editDistance(const std::string& a, const std::string& b);

// The nearest of `known` to `word` when it is within a third of the word's
// length (at least 1, at most 3 edits), or a known name starts with the
// word; empty when none is. Ties go to the first in `known`.
std::string closestName(const std::string& word, const std::vector<std::string>& known);

// " (did you mean \"stick\"?)" for closestName, or "".
std::string didYouMean(const std::string& word, const std::vector<std::string>& known);

}  // namespace asmplan
