// The text forms of part sets: "cap+stick" (a set) and "stick|cap+receptacle"
// (a split into two sides). Errors name the offending part.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/model/PartSet.hpp"
#include "core/model/Product.hpp"

namespace asmplan {

// `text` without leading and trailing spaces and tabs.
std::string trimmed(const std::string& text);

// `text` cut at every `separator`, each piece trimmed.
std::vector<std::string> splitTrimmed(const std::string& text, char separator);

// Parses "a+b+c". Throws InputError(source, place, reason) for an empty set,
// an empty name, an unknown part or a part named twice.
PartSet parsePartSet(const Product& p, const std::string& text, const std::string& source,
                     const std::string& place);

// Parses "A|B" with both sides non-empty and disjoint.
std::pair<PartSet, PartSet> parseSplit(const Product& p, const std::string& text,
                                       const std::string& source, const std::string& place);

// Parses a configuration "a+b,c,d": blocks separated by ',' that hold every
// part of the product exactly once. Errors name the parts missing or repeated.
std::vector<PartSet> parseConfiguration(const Product& p, const std::string& text, const std::string& source,
                                        const std::string& place);

}  // namespace asmplan
