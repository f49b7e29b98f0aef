// libFuzzer harness: the config loader (YAML, the run section, stage entries) on arbitrary text.
#include "pipeline/engine/config.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  aff::fuzz::expectCleanOutcome([&] {
    const aff::PipelineConfig config =
        aff::parseConfig(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
    (void)config;
  });
  return 0;
}
