// The summary of a batch's records (core/batch/BatchResults): how many
// products ended how, and a table of them, as Markdown (DIR/summary.md).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace asmplan {

struct BatchTally {
  std::size_t products = 0, ok = 0, noPlan = 0, failed = 0, timeout = 0, crashed = 0;
  double seconds = 0;  // the products' times added up
};

BatchTally batchTally(const std::vector<nlohmann::ordered_json>& latest);

// "12 products: 10 ok, 2 no plan" (the counts that are not 0).
std::string tallyText(const BatchTally& t);

// `latest`: latestBatchResults(); `title`: the heading's words.
std::string batchSummaryMarkdown(const std::vector<nlohmann::ordered_json>& latest, const std::string& title);

}  // namespace asmplan
