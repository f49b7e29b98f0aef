#include "pipeline/engine/config_node.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>

namespace aff {

std::string SourceLoc::str() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

const ConfigEntry* ConfigNode::find(const std::string& key) const {
  for (const auto& e : entries)
    if (e.key == key) return &e;
  return nullptr;
}

ConfigEntry* ConfigNode::find(const std::string& key) {
  for (auto& e : entries)
    if (e.key == key) return &e;
  return nullptr;
}

ConfigNode& ConfigNode::set(const std::string& key, ConfigNode value, SourceLoc keyLoc) {
  if (ConfigEntry* e = find(key)) {
    e->node = std::move(value);
    e->keyLoc = std::move(keyLoc);
    return e->node;
  }
  entries.push_back({key, std::move(keyLoc), std::move(value)});
  return entries.back().node;
}

std::string ConfigNode::describe() const {
  // Messages quote values: a 30,000-character one is shown by its start and its length.
  constexpr std::size_t kShown = 60, kLong = 100;
  std::string full = describeFully();
  if (full.size() <= kLong) return full;
  return full.substr(0, kShown) + "... (" + std::to_string(full.size()) + " characters)";
}

std::string ConfigNode::describeFully() const {
  switch (kind) {
    case Kind::Null:
      return "null";
    case Kind::Scalar:
      return quoted ? "'" + scalar + "'" : scalar;
    case Kind::Sequence: {
      std::vector<std::string> parts;
      for (const auto& i : items) parts.push_back(i.describeFully());
      return "[" + joinList(parts) + "]";
    }
    case Kind::Map: {
      std::vector<std::string> parts;
      for (const auto& e : entries) parts.push_back(e.key + ": " + e.node.describeFully());
      return "{" + joinList(parts) + "}";
    }
  }
  return {};
}

std::string ConfigNode::kindName() const {
  switch (kind) {
    case Kind::Null:
      return "null";
    case Kind::Scalar:
      return "a scalar";
    case Kind::Sequence:
      return "a list";
    case Kind::Map:
      return "a map";
  }
  return {};
}

std::optional<double> ConfigNode::number() const {
  if (!isScalar() || scalar.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(scalar.c_str(), &end);
  if (end != scalar.c_str() + scalar.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

namespace {
std::string joinDiagnostics(const std::vector<Diagnostic>& list) {
  std::string out;
  for (std::size_t i = 0; i < list.size(); ++i) out += (i ? "\n" : "") + list[i].str();
  return out;
}
}  // namespace

ConfigError::ConfigError(std::vector<Diagnostic> diagnostics)
    : Error(joinDiagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

void Diagnostics::throwIfAny() const {
  if (!list_.empty()) throw ConfigError(list_);
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t bestDistance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    std::vector<std::size_t> row(c.size() + 1);
    for (std::size_t j = 0; j <= c.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= word.size(); ++i) {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= c.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (word[i - 1] == c[j - 1] ? 0 : 1)});
        diagonal = up;
      }
    }
    const bool prefix = c.rfind(word, 0) == 0 || word.rfind(c, 0) == 0;
    const std::size_t d = prefix ? std::min<std::size_t>(row[c.size()], 1) : row[c.size()];
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best;
}

std::string joinList(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? separator : "") + items[i];
  return out;
}

}  // namespace aff
