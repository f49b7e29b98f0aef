// Little helpers for the project's versioned binary formats (descriptors, agglomerated descriptors):
// one header layout (8-byte magic, 32-bit version) for every format, plain values and
// length-prefixed strings, read back with bounds checks that name the file. Values are stored in the
// machine's byte order (little-endian on every supported platform).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

#include "pipeline/core/error.h"

namespace aff {

/// What identifies one binary format: its magic, the version this build writes and reads, what it
/// is called in errors and what to do about a file of another version.
struct BinaryFormat {
  char magic[8];
  std::uint32_t version;
  const char* what;    // "agglomerated descriptor"
  const char* remedy;  // "agglomerate again"
};

class BinaryWriter {
 public:
  template <class T>
  void put(const T& v) {
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void text(const std::string& s) {
    put(std::uint32_t(s.size()));
    bytes_ += s;
  }
  void raw(const char* data, std::size_t n) { bytes_.append(data, n); }
  /// The format's magic and version, the start of every file.
  void header(const BinaryFormat& f) {
    raw(f.magic, sizeof f.magic);
    put(f.version);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class BinaryReader {
 public:
  /// `what` names the format in errors: "<name>: truncated <what>".
  BinaryReader(const std::string& bytes, std::string name, std::string what)
      : bytes_(bytes), name_(std::move(name)), what_(std::move(what)) {}

  template <class T>
  void get(T& v) {
    need(sizeof v);
    std::memcpy(&v, bytes_.data() + pos_, sizeof v);
    pos_ += sizeof v;
  }
  std::string text() {
    std::uint32_t n = 0;
    get(n);
    need(n);
    std::string s = bytes_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  /// Reads and checks the format's magic and version; throws aff::Error "<file>: not an <what> (wrong
  /// magic)" or "<file>: <what> version V is not supported (this build reads W); <remedy>".
  void header(const BinaryFormat& f) {
    if (!magic(f.magic, sizeof f.magic)) throw Error(name_ + ": not an " + f.what + " (wrong magic)");
    std::uint32_t version = 0;
    get(version);
    if (version != f.version)
      throw Error(name_ + ": " + f.what + " version " + std::to_string(version) +
                  " is not supported (this build reads " + std::to_string(f.version) + "); " + f.remedy);
  }
  /// Throws "<file>: <what> says N <items> of B bytes each but holds only R bytes" unless `count`
  /// records of `bytes` each fit in what is left, so a damaged count never allocates past the file.
  void expect(std::uint64_t count, std::size_t bytes, const std::string& items) const {
    if (count > remaining() / std::max<std::size_t>(bytes, 1))
      throw Error(name_ + ": " + what_ + " says " + std::to_string(count) + " " + items + " of " +
                  std::to_string(bytes) + " bytes each but holds only " + std::to_string(remaining()) + " more bytes");
  }
  /// The file's name, for errors.
  const std::string& name() const { return name_; }
  /// True if the next bytes equal `magic` (consumed when they do).
  bool magic(const char* magic, std::size_t n) {
    if (bytes_.size() - pos_ < n || std::memcmp(bytes_.data() + pos_, magic, n) != 0) return false;
    pos_ += n;
    return true;
  }
  std::size_t remaining() const { return bytes_.size() - pos_; }

 private:
  void need(std::size_t n) const {
    if (bytes_.size() - pos_ < n) throw Error(name_ + ": truncated " + what_);
  }
  const std::string& bytes_;
  std::string name_, what_;
  std::size_t pos_ = 0;
};

}  // namespace aff
