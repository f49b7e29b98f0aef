// Little helpers for the project's versioned binary formats (descriptors, agglomerated descriptors):
// append plain values and length-prefixed strings; read them back with bounds checks that name the
// file. Values are stored in the machine's byte order (little-endian on every supported platform).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

#include "pipeline/core/error.h"

namespace aff {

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
