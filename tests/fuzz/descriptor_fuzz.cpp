// libFuzzer harness: the descriptor reader (`<pair>.desc`) on arbitrary bytes.
#include "pipeline/io/descriptor_io.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = aff::fuzz::asFile(data, size, "pair.desc");
  aff::fuzz::expectCleanOutcome([&] {
    const aff::Descriptor d = aff::readDescriptor(path);
    for (const auto& k : d.keypoints)  // accepted means checked: finite, weights in [0, 1]
      if (!(k.weight >= 0 && k.weight <= 1) || !k.position.allFinite() || !k.provenance.allFinite()) std::abort();
  });
  return 0;
}
