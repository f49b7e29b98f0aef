// Throughput of the reader's steps on ScanNet-sized meshes: PLY parsing (binary, ScanNet layout),
// voxel merging and the OpenVDB scene store. Run with scripts/bench.sh (not a test).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "pipeline/io/ply.h"
#include "pipeline/io/vdb_store.h"
#include "pipeline/spatial/voxel_downsample.h"

namespace aff {
namespace {

// A wavy 4 m x 4 m grid mesh with `n` vertices (n a square), coloured.
Mesh gridMesh(std::size_t n) {
  const auto side = std::size_t(std::sqrt(double(n)));
  Mesh m;
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> byte(0, 255);
  for (std::size_t j = 0; j < side; ++j)
    for (std::size_t i = 0; i < side; ++i) {
      const float x = 4.f * float(i) / float(side), y = 4.f * float(j) / float(side);
      m.positions.emplace_back(x, y, 0.1f * std::sin(3 * x) * std::cos(2 * y));
      m.colors.push_back({std::uint8_t(byte(rng)), std::uint8_t(byte(rng)), std::uint8_t(byte(rng)), 255});
    }
  for (std::size_t j = 0; j + 1 < side; ++j)
    for (std::size_t i = 0; i + 1 < side; ++i) {
      const auto a = std::uint32_t(j * side + i), s = std::uint32_t(side);
      m.faces.push_back({a, a + 1, a + s});
      m.faces.push_back({a + 1, a + s + 1, a + s});
    }
  return m;
}

void BM_ParsePlyBinary(benchmark::State& state) {
  const std::string bytes = encodePly(gridMesh(std::size_t(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(parsePly(bytes, "bench.ply"));
  state.SetBytesProcessed(std::int64_t(state.iterations() * bytes.size()));
  state.counters["vertices/s"] =
      benchmark::Counter(double(state.iterations() * state.range(0)), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ParsePlyBinary)->Arg(81 * 1024)->Arg(1 << 20)->Unit(benchmark::kMillisecond);

void BM_VoxelDownsample1cm(benchmark::State& state) {
  const Mesh m = gridMesh(std::size_t(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(voxelDownsample(m, 0.01));
  state.counters["points/s"] =
      benchmark::Counter(double(state.iterations() * state.range(0)), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VoxelDownsample1cm)->Arg(81 * 1024)->Arg(1 << 20)->Unit(benchmark::kMillisecond);

void BM_VdbStoreWriteRead(benchmark::State& state) {
  initializeVdb();
  const PointCloud cloud = voxelDownsample(gridMesh(std::size_t(state.range(0))), 0.01);
  const auto path = std::filesystem::temp_directory_path() / "aff-bench-store.vdb";
  for (auto _ : state) {
    writeScenePoints(path, cloud, 0.01);
    benchmark::DoNotOptimize(readScenePoints(path));
  }
  std::filesystem::remove(path);
  state.counters["stored points"] = double(cloud.size());
  state.counters["points/s"] =
      benchmark::Counter(double(state.iterations() * cloud.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VdbStoreWriteRead)->Arg(81 * 1024)->Arg(1 << 20)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace aff

BENCHMARK_MAIN();
