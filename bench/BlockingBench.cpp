// Directional blocking on the example product and on the real CAD
// assemblies of ../shared/data/aplan, and the simple product from meshes
// to counts.
#include <filesystem>

#include <benchmark/benchmark.h>

#include "core/counting/Counts.hpp"
#include "core/support/JsonReader.hpp"
#include "core/mesh/MeshLoader.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/io/ProductLoader.hpp"

namespace {

using namespace asmplan;
namespace fs = std::filesystem;

const fs::path kRoot = ASMPLAN_SOURCE_DIR;

void BM_SimpleFromMeshesToCounts(benchmark::State& state) {
  for (auto _ : state) {
    ProductAnalysis a(loadProduct((kRoot / "assets/products/simple").string()));
    const BuildResult r = a.buildGraph();
    benchmark::DoNotOptimize(countAll(r.graph));
  }
}
BENCHMARK(BM_SimpleFromMeshesToCounts)->Unit(benchmark::kMillisecond);

void BM_SimpleBlocking(benchmark::State& state) {
  const Product p = loadProduct((kRoot / "assets/products/simple").string());
  const DirectionSet d = candidateDirections(p);
  for (auto _ : state) benchmark::DoNotOptimize(DirectionalBlocking::compute(p, d).sweepsTested());
}
BENCHMARK(BM_SimpleBlocking)->Unit(benchmark::kMillisecond);

// The parts of a manifest folder as a product without liaisons (blocking
// needs only the meshes).
Product manifestProduct(const fs::path& dir) {
  const auto doc = parseJsonFile((dir / "manifest.json").string());
  Product p;
  p.name = dir.filename().string();
  p.operations = defaultOperations();
  for (const auto& part : doc.at("parts")) {
    Part q;
    q.name = part.at("name").get<std::string>();
    q.meshPath = (dir / part.at("mesh").get<std::string>()).string();
    q.mesh = std::make_shared<const TriangleMesh>(loadMesh(q.meshPath));
    p.parts.push_back(std::move(q));
  }
  return p;
}

void BM_AplanBlocking(benchmark::State& state, const std::string& folder) {
  const fs::path dir = kRoot / "../shared/data/aplan" / folder;
  if (!fs::exists(dir / "manifest.json")) {
    state.SkipWithError(("no data at " + dir.string()).c_str());
    return;
  }
  const Product p = manifestProduct(dir);
  const DirectionSet d = candidateDirections(p);
  std::size_t triangles = 0;
  for (const auto& part : p.parts) triangles += part.mesh->triangles.size();
  for (auto _ : state) {
    const auto b = DirectionalBlocking::compute(p, d);
    state.counters["sweeps"] = static_cast<double>(b.sweepsTested());
    state.counters["overlaps"] = static_cast<double>(b.overlaps().size());
  }
  state.counters["parts"] = p.partCount();
  state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK_CAPTURE(BM_AplanBlocking, pen_simple, std::string("001_bourjault_pen_simple"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AplanBlocking, pen_complex, std::string("002_bourjault_pen_complex"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AplanBlocking, clutch, std::string("003_multiplate_clutch"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_AplanBlocking, shear_mold, std::string("004_shear_mold"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_AplanBlocking, centrifugal_pump, std::string("005_centrifugal_pump"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_AplanBlocking, diaphragm_pump, std::string("006_diaphragm_pump"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_AplanBlocking, toy_truck, std::string("008_toy_truck"))->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
