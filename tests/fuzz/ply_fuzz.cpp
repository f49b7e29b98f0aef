// libFuzzer harness: the PLY reader (ASCII and binary, any header) on arbitrary bytes.
#include "pipeline/io/ply.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  aff::fuzz::expectCleanOutcome([&] {
    const aff::Mesh mesh = aff::parsePly(std::string(reinterpret_cast<const char*>(data), size), "fuzz.ply");
    // Whatever it accepts must be consistent: every face names existing vertices.
    for (const auto& f : mesh.faces)
      for (const auto v : f)
        if (v >= mesh.positions.size()) std::abort();
  });
  return 0;
}
