// Helpers shared by the tests: a scratch folder removed afterwards, the message of a reader's error,
// and little-endian byte writers for hand-made binary files.
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "pipeline/core/error.h"

namespace aff::test {

/// A fresh folder under the system temp dir, removed when the test ends.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name =
        std::string("aff-") + (info ? std::string(info->test_suite_name()) + "-" + info->name() : "test");
    for (auto& c : name)
      if (c == '/') c = '_';
    path_ = std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

/// The message of the aff::Error that `read(path)` throws, without the path it starts with (so the
/// expectation need not know the temp folder); "(no error)" when it throws none.
template <class Read>
std::string errorOf(Read read, const std::filesystem::path& path) {
  try {
    read(path);
  } catch (const Error& e) {
    const std::string m = e.what();
    return m.compare(0, path.string().size(), path.string()) == 0 ? m.substr(path.string().size()) : "(unnamed) " + m;
  }
  return "(no error)";
}

template <class T>
void appendLE(std::string& out, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));  // the test machines are little-endian (x86-64)
  out.append(raw, sizeof(T));
}

}  // namespace aff::test
