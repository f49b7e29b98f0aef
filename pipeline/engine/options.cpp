#include "pipeline/engine/options.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

#include "pipeline/core/error.h"

namespace aff {
namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

std::string quote(const ConfigNode& n) { return n.isScalar() ? "'" + n.scalar + "'" : n.describe(); }

std::optional<std::string> parseBool(const ConfigNode& n, bool& out) {
  if (!n.isScalar()) return n.describe() + " is " + n.kindName() + ", not a boolean";
  std::string v = n.scalar;
  std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (!n.quoted && (v == "true" || v == "yes" || v == "on")) return out = true, std::nullopt;
  if (!n.quoted && (v == "false" || v == "no" || v == "off")) return out = false, std::nullopt;
  return quote(n) + " is not a boolean";
}

std::optional<std::string> parseInt(const ConfigNode& n, std::int64_t& out) {
  if (!n.isScalar()) return n.describe() + " is " + n.kindName() + ", not an integer";
  const std::string& s = n.scalar;
  const char* begin = s.data() + (s.size() > 1 && s[0] == '+' ? 1 : 0);
  auto [ptr, ec] = std::from_chars(begin, s.data() + s.size(), out);
  if (ec == std::errc::result_out_of_range) return quote(n) + " is too large";
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty()) return quote(n) + " is not an integer";
  return std::nullopt;
}

std::optional<std::string> parseDouble(const ConfigNode& n, double& out) {
  if (!n.isScalar()) return n.describe() + " is " + n.kindName() + ", not a number";
  const std::string& s = n.scalar;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) return quote(n) + " is not a number";
  if (!std::isfinite(out)) return quote(n) + " is not a finite number";
  return std::nullopt;
}

std::optional<std::string> parseString(const ConfigNode& n, std::string& out) {
  if (!n.isScalar()) return n.describe() + " is " + n.kindName() + ", not a string";
  out = n.scalar;
  return std::nullopt;
}

// A list option also takes a single scalar, as a list of one (as PDAL does).
template <class T, class Parse>
std::optional<std::string> parseList(const ConfigNode& n, std::vector<T>& out, Parse parse) {
  out.clear();
  if (n.isScalar()) {
    T v{};
    if (auto e = parse(n, v)) return e;
    out.push_back(v);
    return std::nullopt;
  }
  if (!n.isSequence()) return n.describe() + " is " + n.kindName() + ", not a list";
  for (std::size_t i = 0; i < n.items.size(); ++i) {
    T v{};
    if (auto e = parse(n.items[i], v)) return "item " + std::to_string(i) + ": " + *e;
    out.push_back(v);
  }
  return std::nullopt;
}

// Whole numbers in full (2000000, not 2e+06: limits and counts read as typed), others as printed by
// a stream (0.0001, 1e-09).
std::string formatNumber(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(std::int64_t(v));
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

OptionSpec::OptionSpec(std::string name, Target target, std::string help)
    : name_(std::move(name)), target_(target), help_(std::move(help)) {}

OptionSpec& OptionSpec::atLeast(double v) { return min_ = v, minExclusive_ = false, *this; }
OptionSpec& OptionSpec::greaterThan(double v) { return min_ = v, minExclusive_ = true, *this; }
OptionSpec& OptionSpec::atMost(double v) { return max_ = v, maxExclusive_ = false, *this; }
OptionSpec& OptionSpec::lessThan(double v) { return max_ = v, maxExclusive_ = true, *this; }
OptionSpec& OptionSpec::oneOf(std::vector<std::string> choices) { return choices_ = std::move(choices), *this; }
OptionSpec& OptionSpec::required() { return required_ = true, *this; }
OptionSpec& OptionSpec::sizeBetween(std::size_t min, std::size_t max) { return size_ = {min, max}, *this; }
OptionSpec& OptionSpec::wholeNumbers() { return whole_ = true, *this; }
OptionSpec& OptionSpec::describedAs(std::string allowed) { return describedAs_ = std::move(allowed), *this; }

const char* optionTypeName(OptionType type) {
  static const char* names[] = {"boolean",         "integer",         "number",    "string",
                                "list of strings", "list of numbers", "YAML value"};
  return names[int(type)];
}
OptionSpec& OptionSpec::nonEmpty() { return nonEmpty_ = true, *this; }
OptionSpec& OptionSpec::selectsItems() { return selectsItems_ = true, *this; }

OptionType OptionSpec::type() const {
  return std::visit(
      Overloaded{[](bool*) { return OptionType::Bool; }, [](std::int64_t*) { return OptionType::Int; },
                 [](int*) { return OptionType::Int; }, [](std::size_t*) { return OptionType::Int; },
                 [](double*) { return OptionType::Double; }, [](std::string*) { return OptionType::String; },
                 [](std::vector<std::string>*) { return OptionType::StringList; },
                 [](std::vector<double>*) { return OptionType::DoubleList; },
                 [](ConfigNode*) { return OptionType::Node; }},
      target_);
}

std::string OptionSpec::allowed() const {
  std::string bounds;
  if (min_) bounds += (minExclusive_ ? " > " : " >= ") + formatNumber(*min_);
  if (max_) bounds += std::string(min_ ? " and" : "") + (maxExclusive_ ? " < " : " <= ") + formatNumber(*max_);
  const std::string choices = choices_.empty() ? "" : joinList(choices_);
  if (!describedAs_.empty()) return describedAs_;
  const std::string count = !size_ ? ""
                            : size_->first == size_->second
                                ? std::to_string(size_->first) + " "
                                : std::to_string(size_->first) + " to " + std::to_string(size_->second) + " ";
  const std::string kind = whole_ ? "whole number" : "number";
  switch (type()) {
    case OptionType::Bool:
      return "true or false";
    case OptionType::Int:
      return "an integer" + bounds;
    case OptionType::Double:
      return "a " + kind + bounds;
    case OptionType::String:
      return choices.empty() ? (nonEmpty_ ? "a non-empty string" : "a string") : "one of: " + choices;
    case OptionType::StringList:
      return std::string(nonEmpty_ ? "a non-empty " : "a ") + (choices.empty() ? "list of " + count + "strings"
                                                               : count.empty() ? "list of: " + choices
                                                                               : "list of " + count + "of: " + choices);
    case OptionType::DoubleList:
      return std::string(nonEmpty_ ? "a non-empty " : "a ") + "list of " + count + kind + "s" +
             (bounds.empty() ? "" : ", each" + bounds);
    case OptionType::Node:
      return "a YAML value";
  }
  return {};
}

std::optional<std::string> OptionSpec::checkNumber(double v) const {
  if (whole_ && v != std::floor(v)) return formatNumber(v) + " is not a whole number";
  const bool low = min_ && (minExclusive_ ? !(v > *min_) : !(v >= *min_));
  const bool high = max_ && (maxExclusive_ ? !(v < *max_) : !(v <= *max_));
  if (low || high) return formatNumber(v) + " is out of range";
  return std::nullopt;
}

std::optional<std::string> OptionSpec::checkSize(const ConfigNode& node, std::size_t n) const {
  if (!size_ || (n >= size_->first && n <= size_->second)) return std::nullopt;
  return node.describe() + " has " + std::to_string(n) + (n == 1 ? " value" : " values");
}

std::optional<std::string> OptionSpec::checkChoice(const std::string& v) const {
  if (choices_.empty() || std::find(choices_.begin(), choices_.end(), v) != choices_.end()) return std::nullopt;
  return "'" + v + "' is not allowed";
}

std::string OptionSpec::hint(const ConfigNode& node) const {
  if (choices_.empty()) return {};
  if (node.isScalar()) return closestMatch(node.scalar, choices_);
  for (const auto& item : node.items)
    if (item.isScalar() && std::find(choices_.begin(), choices_.end(), item.scalar) == choices_.end())
      return closestMatch(item.scalar, choices_);
  return {};
}

std::optional<std::string> OptionSpec::assign(const ConfigNode& node) const {
  // Narrower integers parse as 64 bits, then must fit their type.
  auto narrow = [&](auto* t) -> std::optional<std::string> {
    using T = std::decay_t<decltype(*t)>;
    std::int64_t v = 0;
    if (auto e = parseInt(node, v)) return e;
    if (auto e = checkNumber(double(v))) return e;
    if ((std::is_unsigned_v<T> && v < 0) ||
        (!std::is_unsigned_v<T> && v < std::int64_t(std::numeric_limits<T>::min())) ||
        (sizeof(T) < sizeof(v) && v > std::int64_t(std::numeric_limits<T>::max())))
      return quote(node) + " is out of range";
    *t = T(v);
    return std::nullopt;
  };
  return std::visit(Overloaded{[&](bool* t) { return parseBool(node, *t); },
                               [&](std::int64_t* t) -> std::optional<std::string> {
                                 if (auto e = parseInt(node, *t)) return e;
                                 return checkNumber(double(*t));
                               },
                               [&](int* t) { return narrow(t); }, [&](std::size_t* t) { return narrow(t); },
                               [&](ConfigNode* t) -> std::optional<std::string> {
                                 *t = node;
                                 return std::nullopt;
                               },
                               [&](double* t) -> std::optional<std::string> {
                                 if (auto e = parseDouble(node, *t)) return e;
                                 return checkNumber(*t);
                               },
                               [&](std::string* t) -> std::optional<std::string> {
                                 if (auto e = parseString(node, *t)) return e;
                                 if (nonEmpty_ && t->empty()) return std::string("an empty string is not allowed");
                                 return checkChoice(*t);
                               },
                               [&](std::vector<std::string>* t) -> std::optional<std::string> {
                                 if (auto e = parseList(node, *t, parseString)) return e;
                                 if (nonEmpty_ && t->empty()) return std::string("an empty list is not allowed");
                                 if (auto e = checkSize(node, t->size())) return e;
                                 for (const auto& v : *t)
                                   if (auto e = checkChoice(v)) return e;
                                 return std::nullopt;
                               },
                               [&](std::vector<double>* t) -> std::optional<std::string> {
                                 if (auto e = parseList(node, *t, parseDouble)) return e;
                                 if (nonEmpty_ && t->empty()) return std::string("an empty list is not allowed");
                                 if (auto e = checkSize(node, t->size())) return e;
                                 for (double v : *t)
                                   if (auto e = checkNumber(v)) return e;
                                 return std::nullopt;
                               }},
                    target_);
}

void OptionSpec::captureDefault() {
  std::visit([&](auto* t) { default_ = *t; }, target_);
}

void OptionSpec::resetToDefault() const {
  std::visit([&](auto* t) { *t = std::get<std::decay_t<decltype(*t)>>(default_); }, target_);
}

std::optional<std::string> OptionSpec::validate() const {
  return std::visit(Overloaded{[&](bool*) -> std::optional<std::string> { return std::nullopt; },
                               [&](ConfigNode*) -> std::optional<std::string> { return std::nullopt; },
                               [&](std::int64_t* t) { return checkNumber(double(*t)); },
                               [&](int* t) { return checkNumber(double(*t)); },
                               [&](std::size_t* t) { return checkNumber(double(*t)); },
                               [&](double* t) -> std::optional<std::string> {
                                 if (!std::isfinite(*t)) return formatNumber(*t) + " is not a finite number";
                                 return checkNumber(*t);
                               },
                               [&](std::string* t) -> std::optional<std::string> {
                                 if (nonEmpty_ && t->empty()) return std::string("an empty string is not allowed");
                                 return checkChoice(*t);
                               },
                               [&](std::vector<std::string>* t) -> std::optional<std::string> {
                                 if (nonEmpty_ && t->empty()) return std::string("an empty list is not allowed");
                                 for (const auto& v : *t)
                                   if (auto e = checkChoice(v)) return e;
                                 return std::nullopt;
                               },
                               [&](std::vector<double>* t) -> std::optional<std::string> {
                                 if (nonEmpty_ && t->empty()) return std::string("an empty list is not allowed");
                                 for (double v : *t)
                                   if (auto e = checkNumber(v)) return e;
                                 return std::nullopt;
                               }},
                    target_);
}

std::string OptionSpec::valueJson() const {
  return std::visit(
      Overloaded{
          [](ConfigNode* t) { return nlohmann::json(t->describeFully()).dump(); },
          [](auto* t) { return nlohmann::json(*t).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }},
      target_);
}

OptionSpec& OptionTable::push(OptionSpec spec, std::string defaultText) {
  spec.captureDefault();
  spec.setDefaultText(std::move(defaultText));
  specs_.push_back(std::move(spec));
  return specs_.back();
}

OptionSpec& OptionTable::add(const std::string& name, bool* target, bool def, const std::string& help) {
  *target = def;
  return push(OptionSpec(name, target, help), def ? "true" : "false");
}
OptionSpec& OptionTable::add(const std::string& name, std::int64_t* target, std::int64_t def, const std::string& help) {
  *target = def;
  return push(OptionSpec(name, target, help), std::to_string(def));
}
OptionSpec& OptionTable::add(const std::string& name, double* target, double def, const std::string& help) {
  *target = def;
  return push(OptionSpec(name, target, help), formatNumber(def));
}
OptionSpec& OptionTable::add(const std::string& name, std::string* target, const std::string& def,
                             const std::string& help) {
  *target = def;
  return push(OptionSpec(name, target, help), def.empty() ? "''" : def);
}
OptionSpec& OptionTable::add(const std::string& name, std::vector<std::string>* target, std::vector<std::string> def,
                             const std::string& help) {
  const std::string text = "[" + joinList(def) + "]";
  *target = std::move(def);
  return push(OptionSpec(name, target, help), text);
}
OptionSpec& OptionTable::add(const std::string& name, std::vector<double>* target, std::vector<double> def,
                             const std::string& help) {
  std::vector<std::string> parts;
  for (double d : def) parts.push_back(formatNumber(d));
  *target = std::move(def);
  return push(OptionSpec(name, target, help), "[" + joinList(parts) + "]");
}

OptionSpec& OptionTable::add(const std::string& name, ConfigNode* target, const std::string& help) {
  *target = ConfigNode{};
  return push(OptionSpec(name, target, help), "null");
}
OptionSpec& OptionTable::add(const std::string& name, int* target, int def, const std::string& help) {
  *target = def;
  return push(OptionSpec(name, target, help), std::to_string(def));
}
OptionSpec& OptionTable::add(const std::string& name, std::size_t* target, std::size_t def, const std::string& help) {
  *target = def;
  return push(OptionSpec(name, target, help), std::to_string(def)).atLeast(0);
}

void OptionTable::checkValues(const std::string& context) const {
  for (const auto& s : specs_)
    if (auto problem = s.validate())
      throw Error(context + ": " + s.name() + ": " + *problem + " (allowed: " + s.allowed() + ")");
}

void OptionTable::apply(const ConfigNode& options, const SourceLoc& mapLoc, const std::string& context,
                        Diagnostics& diag, const std::string& path, const std::string& noun) {
  auto at = [&](const std::string& key) { return context + ": " + (path.empty() ? key : path + "." + key) + ": "; };
  origins_.clear();
  for (const auto& spec : specs_) {
    spec.resetToDefault();
    origins_.push_back({spec.name(), mapLoc, false});
  }
  if (!options.isNull() && !options.isMap()) {
    diag.error(options.loc, context + ": " + (path.empty() ? std::string("the file") : path) + ": " +
                                options.describe() + " is " + options.kindName() + ", not a map (allowed: a map of " +
                                noun + " names to values)");
    for (const auto& commit : choiceCommits_) commit();
    return;
  }
  std::vector<std::string> names;
  for (const auto& s : specs_) names.push_back(s.name());
  for (const auto& entry : options.entries) {
    auto it = std::find_if(specs_.begin(), specs_.end(), [&](const OptionSpec& s) { return s.name() == entry.key; });
    if (it == specs_.end()) {
      const std::string near = closestMatch(entry.key, names);
      diag.error(entry.keyLoc, at(entry.key) + "unknown " + noun + " '" + entry.key +
                                   "' (allowed: " + (names.empty() ? "none" : joinList(names)) + ")" +
                                   (near.empty() ? "" : "; did you mean '" + near + "'?"));
      continue;
    }
    auto& origin = origins_[std::size_t(it - specs_.begin())];
    origin = {entry.key, entry.node.loc.line > 0 ? entry.node.loc : entry.keyLoc, true};
    if (auto problem = it->assign(entry.node)) {
      it->resetToDefault();  // never half a list
      origin.valid = false;
      const std::string near = it->hint(entry.node);
      diag.error(origin.loc, at(entry.key) + *problem + " (allowed: " + it->allowed() + ")" +
                                 (near.empty() ? "" : "; did you mean '" + near + "'?"));
    }
  }
  for (std::size_t i = 0; i < specs_.size(); ++i)
    if (specs_[i].isRequired() && !origins_[i].given)
      diag.error(mapLoc,
                 at(specs_[i].name()) + "required " + noun + " is missing (allowed: " + specs_[i].allowed() + ")");
  for (const auto& commit : choiceCommits_) commit();
}

const OptionSpec* OptionTable::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name() == name) return &s;
  return nullptr;
}

SourceLoc OptionTable::locationOf(const std::string& name) const {
  for (const auto& o : origins_)
    if (o.name == name) return o.loc;
  return {};
}

bool OptionTable::valid(const std::string& name) const {
  for (const auto& o : origins_)
    if (o.name == name) return o.valid;
  return true;
}

bool OptionTable::given(const std::string& name) const {
  for (const auto& o : origins_)
    if (o.name == name) return o.given;
  return false;
}

namespace {
std::string tableJson(const std::deque<OptionSpec>& specs, bool withSelection) {
  nlohmann::json out = nlohmann::json::object();  // std::map-backed: keys sorted
  for (const auto& s : specs)
    if (withSelection || !s.isItemSelection()) out[s.name()] = nlohmann::json::parse(s.valueJson());
  return out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}
}  // namespace

std::string OptionTable::resolvedJson() const { return tableJson(specs_, true); }
std::string OptionTable::keyJson() const { return tableJson(specs_, false); }

std::string OptionTable::helpText() const {
  std::ostringstream out;
  for (const auto& s : specs_) {
    out << "  " << s.name() << " (" << optionTypeName(s.type()) << ", "
        << (s.isRequired() ? std::string("required") : "default " + s.defaultText()) << ")\n"
        << "      " << s.help() << "\n"
        << "      allowed: " << s.allowed() << "\n";
  }
  return out.str();
}

}  // namespace aff
