// Nearest-neighbour queries per second of the Embree index (one thread), on ScanNet-sized point sets.
// Run with scripts/bench.sh (not a test).
#include <benchmark/benchmark.h>

#include <random>

#include "pipeline/spatial/nn_index.h"

namespace aff {
namespace {

std::vector<Vec3f> roomPoints(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 5.f), h(0.f, 2.5f);
  std::vector<Vec3f> p;
  for (std::size_t i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), h(rng));
  return p;
}

void BM_NearestEmbree(benchmark::State& state) {
  const NearestNeighbourIndex index(roomPoints(std::size_t(state.range(0)), 1));
  const auto queries = roomPoints(4096, 2);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(index.nearest(queries[i++ & 4095], 0.3f));
  state.counters["queries/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_NearestEmbree)->Arg(100000)->Arg(300000)->Arg(1000000);

void BM_IndexBuild(benchmark::State& state) {
  const auto points = roomPoints(std::size_t(state.range(0)), 3);
  for (auto _ : state) NearestNeighbourIndex index(points);
}
BENCHMARK(BM_IndexBuild)->Arg(300000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace aff

BENCHMARK_MAIN();
