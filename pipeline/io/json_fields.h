// Reading the project's small JSON records (ground truth, pair poses, prediction summaries) with
// errors that name the file and the key path ("surfaces[2].height: expected a number, got a
// string"). Includes nlohmann/json: for the .cpp files of pipeline/io only.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/core/error.h"

namespace aff {

/// Parses `text`; throws aff::Error "<name>: not valid JSON (...)".
inline nlohmann::json parseJson(const std::string& text, const std::string& name) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(name + ": not valid JSON (" + e.what() + ")");
  }
}

// A JSON value with its key path, for errors that say where in the file the problem is.
struct JsonField {
  const nlohmann::json& value;
  std::string path;
  const std::string& file;

  [[noreturn]] void fail(const std::string& problem) const {
    throw Error(file + ": " + (path.empty() ? std::string("the top level") : path) + ": " + problem);
  }
  std::string kind() const {
    return value.is_null()     ? "null"
           : value.is_string() ? "a string"
           : value.is_number() ? "a number"
           : value.is_array()  ? "a list"
           : value.is_object() ? "an object"
                               : "a boolean";
  }
  JsonField at(const std::string& key) const {
    if (!value.is_object()) fail("expected an object, got " + kind());
    const auto it = value.find(key);
    const std::string sub = path.empty() ? key : path + "." + key;
    if (it == value.end()) throw Error(file + ": " + sub + ": missing");
    return {*it, sub, file};
  }
  JsonField at(std::size_t i) const { return {value[i], path + "[" + std::to_string(i) + "]", file}; }
  std::size_t size() const {
    if (!value.is_array()) fail("expected a list, got " + kind());
    return value.size();
  }
  std::string text() const {
    if (!value.is_string()) fail("expected a string, got " + kind());
    return value.get<std::string>();
  }
  /// A whole number >= 0.
  std::size_t count() const {
    if (!value.is_number_unsigned())
      fail("expected a count, got " + (value.is_number() ? std::string("a negative or fractional number") : kind()));
    return value.get<std::size_t>();
  }
  /// An object of counts by name.
  std::map<std::string, std::size_t> counts() const {
    if (!value.is_object()) fail("expected an object of counts, got " + kind());
    std::map<std::string, std::size_t> out;
    for (const auto& [k, v] : value.items()) out[k] = JsonField{v, path + "." + k, file}.count();
    return out;
  }
  bool boolean() const {
    if (!value.is_boolean()) fail("expected true or false, got " + kind());
    return value.get<bool>();
  }
  bool has(const std::string& key) const { return value.is_object() && value.contains(key); }
  double number() const {
    if (!value.is_number()) fail("expected a number, got " + kind());
    const double v = value.get<double>();
    if (!std::isfinite(v)) fail("expected a finite number");
    return v;
  }
  template <int N>
  Eigen::Matrix<double, N, 1> vector() const {
    if (size() != std::size_t(N)) fail("expected " + std::to_string(N) + " numbers, got " + std::to_string(size()));
    Eigen::Matrix<double, N, 1> v;
    for (int k = 0; k < N; ++k) v[k] = at(std::size_t(k)).number();
    return v;
  }
};

}  // namespace aff
