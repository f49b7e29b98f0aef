// What every harness shares: readers that take a path get the fuzzer's bytes through a file in a
// scratch folder (one per process), and the only outcome a harness accepts besides success is the
// project's own error type: anything else (a crash, a sanitizer report, another exception, a hang
// past -timeout) is a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "pipeline/core/error.h"

namespace aff::fuzz {

/// The fuzzer's bytes as a file, rewritten for each input.
inline std::filesystem::path asFile(const std::uint8_t* data, std::size_t size, const std::string& name) {
  static const std::filesystem::path dir = [] {
    const char* base = std::getenv("TMPDIR");
    auto d = std::filesystem::path(base ? base : "/tmp") / ("aff-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  const auto path = dir / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path;
}

/// Runs `read`; aff::Error (the reader refusing the input with a message) is a fine outcome.
template <class Read>
void expectCleanOutcome(Read read) {
  try {
    read();
  } catch (const Error& e) {
    if (std::string(e.what()).empty()) std::abort();  // a refusal must say why
  }
}

}  // namespace aff::fuzz
