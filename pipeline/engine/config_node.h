// The parsed configuration as the project's own tree, so that yaml-cpp stays inside config.cpp and
// every value keeps where it came from (file:line:col) for error messages.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/core/error.h"

namespace aff {

/// A place in a config file (1-based line and column; 0 when unknown) or a pseudo-file such as
/// "--set stages.read.options.voxel_size".
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;
  /// "file:line:col", or just "file" when no line is known.
  std::string str() const;
};

struct ConfigEntry;

/// A YAML value: null, a scalar (kept as text), a sequence or a map (in file order).
struct ConfigNode {
  enum class Kind { Null, Scalar, Sequence, Map };
  Kind kind = Kind::Null;
  std::string scalar;
  bool quoted = false;  // a quoted scalar is always a string, never a number or boolean
  std::vector<ConfigNode> items;
  std::vector<ConfigEntry> entries;
  SourceLoc loc;

  bool isNull() const { return kind == Kind::Null; }
  bool isScalar() const { return kind == Kind::Scalar; }
  bool isSequence() const { return kind == Kind::Sequence; }
  bool isMap() const { return kind == Kind::Map; }
  const ConfigEntry* find(const std::string& key) const;
  ConfigEntry* find(const std::string& key);
  /// Sets (or adds) a map entry; the node must be a map.
  ConfigNode& set(const std::string& key, ConfigNode value, SourceLoc keyLoc);
  /// The value written compactly for messages: `-1`, `[a, b]`, `{k: v}`, `null`; beyond 100
  /// characters its first 60 and its length.
  std::string describe() const;
  /// The same, whatever its length.
  std::string describeFully() const;
  /// "a scalar", "a list", "a map" or "null".
  std::string kindName() const;
  /// The value of a scalar that is a finite number; nothing otherwise.
  std::optional<double> number() const;
};

/// A map entry: the key, where the key is written, and its value.
struct ConfigEntry {
  std::string key;
  SourceLoc keyLoc;
  ConfigNode node;
};

/// One problem found in a config, located in its file.
struct Diagnostic {
  SourceLoc loc;
  std::string message;
  std::string str() const { return loc.str() + ": error: " + message; }
};

/// Every problem found in a config before anything ran; what() lists them one per line.
class ConfigError : public Error {
 public:
  explicit ConfigError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// Collects diagnostics so that a config reports all of its errors at once.
class Diagnostics {
 public:
  void error(const SourceLoc& loc, std::string message) { list_.push_back({loc, std::move(message)}); }
  bool empty() const { return list_.empty(); }
  std::size_t size() const { return list_.size(); }
  /// Throws ConfigError if any error was recorded.
  void throwIfAny() const;
  const std::vector<Diagnostic>& list() const { return list_; }
  void append(const std::vector<Diagnostic>& more) { list_.insert(list_.end(), more.begin(), more.end()); }

 private:
  std::vector<Diagnostic> list_;
};

/// The closest of `candidates` to `word` by edit distance, or "" if none is close.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

/// "a, b, c".
std::string joinList(const std::vector<std::string>& items, const std::string& separator = ", ");

}  // namespace aff
