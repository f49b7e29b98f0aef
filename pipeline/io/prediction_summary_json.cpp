#include "pipeline/io/prediction_summary_json.h"

#include <nlohmann/json.hpp>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"

namespace aff {

std::string formatPredictionSummary(const PredictionSummary& s) {
  const nlohmann::json j = {{"scene", s.scene},
                            {"mode", s.mode},
                            {"cell_size", s.cellSize ? nlohmann::json(*s.cellSize) : nlohmann::json()},
                            {"backend", s.backend},
                            {"kernel", s.kernel},
                            {"threshold", s.threshold},
                            {"scene_points", s.scenePoints},
                            {"test_points", s.testPoints},
                            {"search_radius", s.searchRadius},
                            {"pairs", s.pairs},
                            {"centroids", s.centroids},
                            {"keypoints", s.keypoints},
                            {"matches", s.matches},
                            {"test_points_with_a_match", s.testPointsWithAMatch},
                            {"matches_per_category", s.matchesPerCategory},
                            {"matches_per_pair", s.matchesPerPair}};
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void writePredictionSummary(const std::filesystem::path& path, const PredictionSummary& s) {
  writeFileAtomic(path, formatPredictionSummary(s));
}

PredictionSummary readPredictionSummary(const std::filesystem::path& path) {
  const std::string name = path.string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readFile(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(name + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw Error(name + ": expected a JSON object");
  auto at = [&](const char* key) -> const nlohmann::json& {
    if (!j.contains(key)) throw Error(name + ": " + key + ": missing");
    return j.at(key);
  };
  auto text = [&](const char* key) {
    if (!at(key).is_string()) throw Error(name + ": " + key + ": expected a string");
    return at(key).get<std::string>();
  };
  auto number = [&](const char* key) {
    if (!at(key).is_number()) throw Error(name + ": " + key + ": expected a number");
    return at(key).get<double>();
  };
  auto count = [&](const char* key) {
    if (!at(key).is_number_unsigned()) throw Error(name + ": " + key + ": expected a count");
    return at(key).get<std::size_t>();
  };
  auto counts = [&](const char* key) {
    std::map<std::string, std::size_t> m;
    if (!at(key).is_object()) throw Error(name + ": " + key + ": expected an object of counts");
    for (const auto& [k, v] : at(key).items()) {
      if (!v.is_number_unsigned()) throw Error(name + ": " + key + "." + k + ": expected a count");
      m[k] = v.get<std::size_t>();
    }
    return m;
  };
  PredictionSummary s;
  s.scene = text("scene");
  s.mode = text("mode");
  if (s.mode != "agglomerated" && s.mode != "single")
    throw Error(name + ": mode: '" + s.mode + "' is not one of agglomerated, single");
  if (!at("cell_size").is_null()) s.cellSize = number("cell_size");
  s.backend = text("backend");
  s.kernel = text("kernel");
  s.threshold = number("threshold");
  s.scenePoints = count("scene_points");
  s.testPoints = count("test_points");
  s.searchRadius = number("search_radius");
  s.pairs = count("pairs");
  s.centroids = count("centroids");
  s.keypoints = count("keypoints");
  s.matches = count("matches");
  s.testPointsWithAMatch = count("test_points_with_a_match");
  s.matchesPerCategory = counts("matches_per_category");
  s.matchesPerPair = counts("matches_per_pair");
  return s;
}

}  // namespace aff
