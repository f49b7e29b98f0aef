// libFuzzer harness: the ScanNet <scene>.txt parser (axisAlignment, sceneType, anything else).
#include <cmath>

#include "pipeline/io/scannet.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  aff::fuzz::expectCleanOutcome([&] {
    const aff::SceneMeta meta =
        aff::parseSceneMeta(std::string(reinterpret_cast<const char*>(data), size), "scene0000_00.txt");
    if (meta.axisAlignment)
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
          if (!std::isfinite((*meta.axisAlignment)(r, c))) std::abort();  // accepted means finite
  });
  return 0;
}
