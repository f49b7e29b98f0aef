// The afforded places of a scene's ground truth as the evaluation counts them: every surface, bar
// and basin (a test point within surface_tolerance of it lands there) and every library object
// that affords something as a whole (its box), each with the furniture model it belongs to; and
// the tallies per place (predictions that landed, valid ones) that give recall of places and
// precision per furniture model (places.csv, summary.json's by_model).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "pipeline/core/groundtruth.h"
#include "pipeline/core/types.h"
#include "stages/evaluate/oracle.h"

namespace aff {

struct AffordedPlace {
  std::string name;   // the object it belongs to
  std::string model;  // the furniture's catalogue model, or the object's name where it has none
  std::string shape;  // surface, bar, basin, or object (a library object's box)
  Aabb region;        // where a test point lands on it
};

/// The places of `truth` by category.
std::map<std::string, std::vector<AffordedPlace>> affordedPlaces(const SceneGroundTruth& truth, double tolerance);

/// The broad tops of `truth` the oracle knows (its Place and Sit surfaces): see SceneOracle::setKnownTops.
std::vector<KnownTop> knownTopsOf(const SceneGroundTruth& truth);

/// What landed on one place: predictions at or above the threshold, and those the oracle accepts.
struct PlaceCount {
  std::size_t predictions = 0, valid = 0;
};

/// Per place of a scene, by category (the same order as affordedPlaces()).
using PlaceCounts = std::map<std::string, std::vector<PlaceCount>>;
PlaceCounts emptyCounts(const std::map<std::string, std::vector<AffordedPlace>>& places);

/// One furniture model's (or object's) totals in one category.
struct ModelTally {
  std::size_t places = 0, reached = 0, predictions = 0, valid = 0;
};

/// Adds a scene's counts: to `byModel` (model -> category -> totals) and as rows of places.csv
/// (`run,scene,category,object,model,shape,predictions,valid,reached`) to `csv`.
void addPlaceCounts(const std::string& run, const std::string& scene,
                    const std::map<std::string, std::vector<AffordedPlace>>& places, const PlaceCounts& counts,
                    std::map<std::string, std::map<std::string, ModelTally>>& byModel, std::string& csv);

/// The header line of places.csv.
const char* placesCsvHeader();

}  // namespace aff
