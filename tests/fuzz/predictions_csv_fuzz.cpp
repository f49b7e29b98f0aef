// libFuzzer harness: the predictions CSV reader (`<scene>.csv`) on arbitrary bytes.
#include "pipeline/io/predictions_csv.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = aff::fuzz::asFile(data, size, "scene0000_00.csv");
  aff::fuzz::expectCleanOutcome([&] {
    for (const auto& p : aff::readPredictionsCsv(path))
      if (!(p.score >= 0 && p.score <= 1)) std::abort();  // accepted means checked
  });
  return 0;
}
