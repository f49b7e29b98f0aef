// libFuzzer harness: the agglomerated descriptor reader (`agglomerated_<e>.bin`) on arbitrary bytes.
#include "pipeline/io/descriptor_io.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = aff::fuzz::asFile(data, size, "agglomerated_0.0100.bin");
  aff::fuzz::expectCleanOutcome([&] { (void)aff::readAgglomerated(path); });
  return 0;
}
