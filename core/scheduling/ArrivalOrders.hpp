// The arrival orders a workstation is evaluated on: every order of the N
// parts, a seeded random sample of distinct orders, or orders the user lists.
// Text forms: "all", "sample:K:SEED", or orders separated by ';', each as
// part names separated by ',' ("cap,stick,receptacle,handle; ...").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/model/Product.hpp"

namespace asmplan {

using ArrivalOrder = std::vector<int>;  // part indices, each exactly once

// The most orders "all" may enumerate (9! = 362880).
inline constexpr int kMaxPartsForAllOrders = 9;

// Parses the text. Throws InputError(source, place, reason); "all" is
// refused for more than kMaxPartsForAllOrders parts, with the count.
std::vector<ArrivalOrder> arrivalOrders(const Product& p, const std::string& text, const std::string& source);

// Every order in lexicographic order of part indices.
std::vector<ArrivalOrder> allOrders(int n);

// K distinct orders drawn uniformly (every order when K >= N!), sorted
// lexicographically. The generator is specified here, so a seed gives the
// same orders on every machine: SplitMix64, and Fisher-Yates shuffles with
// rejection sampling for the bounded draws.
std::vector<ArrivalOrder> sampledOrders(int n, std::uint64_t k, std::uint64_t seed);

}  // namespace asmplan
