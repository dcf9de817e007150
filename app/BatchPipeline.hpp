// One product of `asmplan batch`: the stages the user chose, each an
// asmplan command run as a child process (app/ChildProcess), in this order:
// import (meshes into DIR/products/NAME), cluster (only when the flat
// product has too many splits to build), graph (the exact counts), plan (the
// best plans into DIR/plans/NAME.json), render (DIR/diagrams/NAME.png) and
// animate (DIR/animations/NAME.mp4). The stages' messages go to
// DIR/logs/NAME.log. A product folder of the user's is only read: when it
// must be clustered, the batch clusters a copy in DIR/products/NAME.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/batch/BatchList.hpp"

namespace asmplan::app {

struct BatchStages {
  bool import = true, cluster = true, graph = true, plan = true, render = false, animate = false;
};

// The stage names, in pipeline order, as --stages takes them.
inline constexpr const char* kBatchStageNames[] = {"import", "cluster", "graph", "plan", "render", "animate"};

struct BatchSettings {
  std::filesystem::path out;  // DIR
  BatchStages stages;
  double timeoutSeconds = 0;  // a product's whole pipeline; 0: none
  std::string maxMemory;      // passed to the commands that build a graph ("" : their default)
  double maxSplits = 0;       // above this the cluster stage clusters (the graph stage's --max-splits)
};

// The product's record for DIR/results.jsonl (docs/batch.md); nullopt when
// this process was asked to stop (Ctrl-C) before the product finished: it
// is not recorded, and runs again next time.
std::optional<nlohmann::ordered_json> runBatchProduct(const BatchEntry& entry, const BatchSettings& settings);

}  // namespace asmplan::app
