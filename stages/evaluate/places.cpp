#include "stages/evaluate/places.h"

namespace aff {

std::map<std::string, std::vector<AffordedPlace>> affordedPlaces(const SceneGroundTruth& truth, double tolerance) {
  std::map<std::string, std::vector<AffordedPlace>> out;
  for (const auto& s : truth.surfaces) {
    Aabb r;
    r.extend(Vec3d(s.min.x() - tolerance, s.min.y() - tolerance, s.height - tolerance));
    r.extend(Vec3d(s.max.x() + tolerance, s.max.y() + tolerance, s.height + tolerance));
    out[s.affordance].push_back({s.object, s.model.empty() ? s.object : s.model, s.shape, r});
  }
  for (const auto& o : truth.libraryObjects) {
    if (o.affordance.empty()) continue;
    Aabb r;
    r.extend(o.min - Vec3d::Constant(tolerance));
    r.extend(o.max + Vec3d::Constant(tolerance));
    out[o.affordance].push_back({o.object, o.model.empty() ? o.object : o.model, "object", r});
  }
  return out;
}

std::vector<KnownTop> knownTopsOf(const SceneGroundTruth& truth) {
  std::vector<KnownTop> out;
  for (const auto& s : truth.surfaces)
    if (s.shape == "surface" && (s.affordance == "Place" || s.affordance == "Sit"))
      out.push_back({s.min, s.max, s.height});
  return out;
}

PlaceCounts emptyCounts(const std::map<std::string, std::vector<AffordedPlace>>& places) {
  PlaceCounts out;
  for (const auto& [category, list] : places) out[category].assign(list.size(), PlaceCount{});
  return out;
}

const char* placesCsvHeader() { return "run,scene,category,object,model,shape,predictions,valid,reached\n"; }

void addPlaceCounts(const std::string& run, const std::string& scene,
                    const std::map<std::string, std::vector<AffordedPlace>>& places, const PlaceCounts& counts,
                    std::map<std::string, std::map<std::string, ModelTally>>& byModel, std::string& csv) {
  for (const auto& [category, list] : places) {
    const auto& c = counts.at(category);
    for (std::size_t k = 0; k < list.size(); ++k) {
      ModelTally& t = byModel[list[k].model][category];
      ++t.places;
      t.reached += c[k].valid > 0;
      t.predictions += c[k].predictions;
      t.valid += c[k].valid;
      // Catalogue ids hold no commas or quotes ("Blend Swap CC-0#thonet"); quoted all the same.
      csv += run + "," + scene + "," + category + "," + list[k].name + ",\"" + list[k].model + "\"," + list[k].shape +
             "," + std::to_string(c[k].predictions) + "," + std::to_string(c[k].valid) + "," +
             std::to_string(c[k].valid > 0 ? 1 : 0) + "\n";
    }
  }
}

}  // namespace aff
