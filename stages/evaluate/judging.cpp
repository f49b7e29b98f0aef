#include "stages/evaluate/judging.h"

#include <tbb/blocked_range.h>

#include <algorithm>
#include <cstdio>

#include "pipeline/core/parallel.h"

namespace aff {

namespace {
bool inside(const Aabb& box, const Vec3d& p) {
  return (p.array() >= box.min.array()).all() && (p.array() <= box.max.array()).all();
}
}  // namespace

double floorHeight(const std::vector<Vec3f>& points) {
  if (points.empty()) return 0;
  std::vector<float> z;
  z.reserve(points.size());
  for (const auto& p : points) z.push_back(p.z());
  const std::size_t k = z.size() / 100;
  std::nth_element(z.begin(), z.begin() + std::ptrdiff_t(k), z.end());
  return z[k];
}

std::string judgeRun(const SceneOracle& oracle, OracleLibrary& library, const std::vector<Prediction>& rows,
                     const std::map<std::string, std::vector<AffordedPlace>>& afforded, double floorZ, double threshold,
                     bool allScores, bool refined, RunTally& t, PlaceCounts& reached) {
  library.prepare(rows);
  std::vector<Verdict> verdicts(rows.size());
  std::vector<int> landed(rows.size(), -1);  // index into afforded[category], or -1
  // Grain 16: a verdict costs tens of microseconds.
  parallelFor(tbb::blocked_range<std::size_t>(0, rows.size(), 16), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      verdicts[i] = library.judge(oracle, rows[i]);
      const auto places = afforded.find(rows[i].category);
      if (places == afforded.end()) continue;
      for (std::size_t k = 0; k < places->second.size(); ++k)
        if (inside(places->second[k].region, rows[i].position)) landed[i] = int(k);
    }
  });
  std::string csv =
      "scene,test_point,pair,category,orientation,score,valid,reason,inside,deepest,near_field,support,above,bar,"
      "under,seat,outlet_sectors,lands_on\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Prediction& p = rows[i];
    const Verdict& v = verdicts[i];
    const std::string lands = landed[i] >= 0 ? afforded.at(p.category)[std::size_t(landed[i])].name : "";
    char line[160];
    std::snprintf(line, sizeof line, ",%llu,", (unsigned long long)p.testPoint);
    csv += p.scene + line + p.pair + "," + p.category + "," + std::to_string(p.orientation) + ",";
    std::snprintf(line, sizeof line, "%.6f,%d,%s,%zu,%.4f,%.3f,%zu,%zu,%zu,%zu,%zu,%d,", p.score, int(v.valid()),
                  v.reason, v.inside, v.deepest, v.nearField, v.support, v.above, v.bar, v.under, v.seat,
                  v.outletSectors);
    csv += line + lands + "\n";
    if (allScores && !refined) {
      for (const std::string& c : {p.category, std::string("all")}) {
        t.roc[c].first.push_back(p.score);
        t.roc[c].second.push_back(v.valid());
      }
    }
    if (p.score < threshold) continue;
    for (const std::string& c : {p.category, std::string("all")}) {
      t.byCategory[c].add(v);
      if (refined) t.refined[c].add(v);
    }
    if (p.category == "Place" && p.position.z() > floorZ + 0.1) t.placeAboveFloor.add(v);
    if (landed[i] >= 0) {
      PlaceCount& c = reached[p.category][std::size_t(landed[i])];
      ++c.predictions;
      c.valid += v.valid();
    }
  }
  return csv;
}

}  // namespace aff
