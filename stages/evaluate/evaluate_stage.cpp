#include "stages/evaluate/evaluate_stage.h"

#include <tbb/blocked_range.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "pipeline/core/error.h"
#include "pipeline/core/groundtruth.h"
#include "pipeline/core/names.h"
#include "pipeline/core/parallel.h"
#include "pipeline/engine/progress.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/groundtruth_json.h"
#include "pipeline/io/ply.h"
#include "pipeline/io/prediction_summary_json.h"
#include "pipeline/io/predictions_csv.h"
#include "pipeline/io/vdb_store.h"
#include "stages/evaluate/metrics.h"
#include "stages/evaluate/oracle_library.h"
#include "stages/evaluate/places.h"
#include "stages/evaluate/report.h"

namespace aff {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* kSceneStage = "readers.scannet";
const char* kPredictStage = "predict.affordances";
const char* kObjectStage = "assets.objects";
const char* kPairStage = "assets.pairs";
const std::vector<std::string> kCategories = {"Fill", "Hang", "Place", "Ride", "Sit"};

using Afforded = AffordedPlace;

bool inside(const Aabb& box, const Vec3d& p) {
  return (p.array() >= box.min.array()).all() && (p.array() <= box.max.array()).all();
}

// The height the floor is at: the lowest percent of the scene's points (robust to stray points
// below it).
double floorHeight(const std::vector<Vec3f>& points) {
  if (points.empty()) return 0;
  std::vector<float> z;
  z.reserve(points.size());
  for (const auto& p : points) z.push_back(p.z());
  const std::size_t k = z.size() / 100;
  std::nth_element(z.begin(), z.begin() + std::ptrdiff_t(k), z.end());
  return z[k];
}

// Counts of the oracle's verdicts in one group of predictions.
struct Tally {
  std::size_t judged = 0, valid = 0;
  std::map<std::string, std::size_t> reasons;
  void add(const Verdict& v) {
    ++judged;
    valid += v.valid();
    ++reasons[v.reason];
  }
  json toJson() const {
    return {{"predictions", judged},
            {"valid", valid},
            {"precision", judged ? json(double(valid) / double(judged)) : json()},
            {"reasons", reasons}};
  }
};

}  // namespace

// One prediction stage among the inputs.
struct EvaluateStage::Run {
  std::string tag;
  std::string mode;  // agglomerated or single
  std::optional<double> cellSize;
  bool allScores = false;      // the tables hold scores below the run's threshold (write_all_scores)
  double scoresFrom = 0;       // the lowest score every table of the run holds (the highest of the scenes')
  bool collisionTest = false;  // its matches were tested for collision (every scene)
  std::map<std::string, std::size_t> rejected;  // matches the collision test removed, by category and "all"
  struct Table {
    fs::path path;                    // the scene's predictions table
    double threshold;                 // the threshold its prediction stage used
    std::optional<fs::path> refined;  // its refined near misses' matches (predict's refine), if any
  };
  std::map<std::string, Table> tables;  // per scene
};

namespace {

// Per run: the verdicts' tallies by category, Place above the floor, the afforded places that
// received a valid prediction, and the ROC's (score, valid) pairs by category.
struct RunTally {
  std::map<std::string, Tally> byCategory;  // every match: the test points' and the refined ones
  std::map<std::string, Tally> refined;     // the refined matches alone
  Tally placeAboveFloor;
  std::map<std::string, std::pair<std::size_t, std::size_t>> surfaces;  // category -> (reached, total)
  std::map<std::string, std::map<std::string, ModelTally>> byModel;     // model -> category -> places' totals
  std::map<std::string, std::pair<std::vector<double>, std::vector<bool>>> roc;
};

// Judges one run's rows of one scene (its test points' table, or its refined matches: no ROC
// then, as they were chosen for their scores): adds to the run's tallies, marks the afforded places
// a valid match landed on in `reached`, and returns the oracle table.
std::string judgeRun(const SceneOracle& oracle, OracleLibrary& library, const std::vector<Prediction>& rows,
                     const std::map<std::string, std::vector<Afforded>>& afforded, double floorZ, double threshold,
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

// Per furniture model (or library object) and category: its places, those reached (a valid
// prediction landed), the predictions that landed and the valid ones, with recall and precision.
json byModelJson(const std::map<std::string, std::map<std::string, ModelTally>>& byModel) {
  json out = json::object();
  for (const auto& [model, categories] : byModel)
    for (const auto& [cat, t] : categories)
      out[model][cat] = {{"places", t.places},
                         {"reached", t.reached},
                         {"recall", t.places ? json(double(t.reached) / double(t.places)) : json()},
                         {"predictions", t.predictions},
                         {"valid", t.valid},
                         {"precision", t.predictions ? json(double(t.valid) / double(t.predictions)) : json()}};
  return out;
}

// A run's part of summary.json; its ROC curves go to `rocs`.
json runSummary(const std::string& tag, const std::string& mode, const std::optional<double>& cellSize, bool allScores,
                const RunTally& t, double threshold, double rocFrom, bool collisionTest,
                const std::map<std::string, std::size_t>& rejected, std::vector<RocResult>& rocs) {
  json oracleJson = json::object(), refinedJson = json::object(), surfaces = json::object(), rocJson = json::object();
  for (const auto& [cat, tally] : t.byCategory) oracleJson[cat] = tally.toJson();
  for (const auto& [cat, tally] : t.refined) refinedJson[cat] = tally.toJson();
  for (const auto& [cat, counts] : t.surfaces)
    surfaces[cat] = {{"reached", counts.first},
                     {"afforded", counts.second},
                     {"recall", counts.second ? json(double(counts.first) / double(counts.second)) : json()}};
  for (const auto& [cat, data] : t.roc) {
    RocResult roc{tag, cat, rocCurve(data.first, data.second, 20, rocFrom)};
    const auto best = bestByF1(roc.curve);
    const auto at = std::find_if(roc.curve.begin(), roc.curve.end(),
                                 [&](const RocPoint& p) { return std::abs(p.threshold - threshold) < 1e-9; });
    rocJson[cat] = {{"best_threshold", best ? json(best->threshold) : json()},
                    {"best_f1", best ? json(*best->f1()) : json()},
                    {"at_threshold", at == roc.curve.end() ? json()
                                                           : json({{"precision", formatMeasure(at->precision())},
                                                                   {"recall", formatMeasure(at->recall())}})}};
    rocs.push_back(std::move(roc));
  }
  return {{"mode", mode},
          {"cell_size", cellSize ? json(*cellSize) : json()},
          {"all_scores", allScores},
          {"oracle", oracleJson},
          {"refined", refinedJson},
          {"place_above_floor", t.placeAboveFloor.toJson()},
          {"surface_recall", surfaces},
          {"by_model", byModelJson(t.byModel)},
          {"roc", rocJson},
          {"collision_test", collisionTest},
          {"rejected_by_collision", rejected}};
}

// Per category and "all": the calibrated threshold (best F1 against the baseline) and its measures.
json calibratedJson(const BaselineResult& b) {
  json out = {{"from", b.calibrationFrom}, {"categories", json::object()}};
  for (const auto& cat : b.calibration.categories()) {
    const auto best = b.calibration.best(cat, b.calibrationFrom);
    if (!best) continue;
    out["categories"][cat] = {{"threshold", best->threshold},
                              {"tp", best->counts.tp},
                              {"fp", best->counts.fp},
                              {"fn", best->counts.fn},
                              {"precision", formatMeasure(best->counts.precision())},
                              {"recall", formatMeasure(best->counts.recall())},
                              {"f1", formatMeasure(best->counts.f1())}};
  }
  return out;
}

}  // namespace

StageInfo EvaluateStage::registration() {
  return {"evaluate.affordances",
          "Judges every prediction with a geometric oracle and the scenes' ground truth, and compares the "
          "agglomerated descriptor with the single baseline (paper Table I, Fig. 9) and the oracle's ROC",
          false, 1, [] { return std::make_unique<EvaluateStage>(); }};
}

void EvaluateStage::declareOptions(OptionTable& o) {
  o.add("threshold", &threshold_, 0.0,
        "A prediction is a (test point, pair, orientation) scored at or above this, in every run compared. 0: the "
        "threshold the prediction stages recorded (they must agree); a number: every run judged at it, and the log "
        "says where that is not a run's own.")
      .atLeast(0)
      .atMost(1);
  o.add("roc_min_score", &rocMinScore_, 0.3,
        "Runs with every score written: the ROC judges the rows scored at or above this (lower: a longer curve, "
        "more to judge).")
      .atLeast(0)
      .atMost(1);
  o.add("surface_tolerance", &surfaceTolerance_, 0.03,
        "How near a test point must come to an afforded surface's top (or a library object's box) of the ground "
        "truth to land on it, metres.")
      .greaterThan(0)
      .atMost(0.5);
  oracle_.declare(o);
  o.add("scenes", &scenes_, {}, "Scene names or shell globs; empty: every scene of the input.");
}

void EvaluateStage::checkOptions(StageCheck& check) {
  int scenes = 0, predictions = 0, objects = 0, pairs = 0;
  for (const auto& t : check.inputTypes()) {
    if (t == kSceneStage)
      ++scenes;
    else if (t == kPredictStage)
      ++predictions;
    else if (t == kObjectStage)
      ++objects;
    else if (t == kPairStage)
      ++pairs;
    else
      check.inputError("a " + t + " stage is not an input of evaluate.affordances (allowed: " + kSceneStage + ", " +
                       kPredictStage + ", " + kObjectStage + ", " + kPairStage + ")");
  }
  if (scenes != 1)
    check.inputError(std::string("needs exactly one ") + kSceneStage + " input (got " + std::to_string(scenes) + ")");
  if (objects != 1)
    check.inputError(std::string("needs exactly one ") + kObjectStage + " input, the query objects' meshes (got " +
                     std::to_string(objects) + ")");
  if (predictions < 1) check.inputError(std::string("needs at least one ") + kPredictStage + " input (got 0)");
  if (pairs > 1)
    check.inputError(std::string("takes at most one ") + kPairStage + " input, the training poses (got " +
                     std::to_string(pairs) + ")");
}

std::vector<EvaluateStage::Run> EvaluateStage::loadRuns(StageContext& ctx, Hasher& key) const {
  std::vector<Run> runs;
  for (const auto& in : ctx.inputs()) {
    if (in.type != kPredictStage) continue;
    Run run;
    run.tag = in.tag;
    for (const auto& item : in.items) {
      if (!item.ok() || !matchesAny(item.name, scenes_)) continue;
      const FileRecord* table = item.file("predictions");
      const FileRecord* summaryFile = item.file("summary");
      if (!table || !summaryFile) continue;
      key.text(in.tag).text(item.name).text(table->hash).text(summaryFile->hash);
      const PredictionSummary summary = readPredictionSummary(ctx.resolve(*summaryFile));
      if (!run.mode.empty() && (summary.mode != run.mode || summary.cellSize != run.cellSize))
        throw Error("stage '" + in.tag + "': scene " + item.name + " was predicted in another mode or cell size");
      run.mode = summary.mode;
      run.cellSize = summary.cellSize;
      run.tables[item.name] = {ctx.resolve(*table), summary.threshold, std::nullopt};
      if (const FileRecord* refined = item.file("refined")) {
        key.text(refined->hash);
        run.tables[item.name].refined = ctx.resolve(*refined);
      }
      run.scoresFrom = std::max(run.scoresFrom, summary.scoresFrom);
      run.collisionTest = (run.tables.size() == 1 || run.collisionTest) && summary.collisionTest;  // every scene's
      run.rejected["all"] += summary.rejectedByCollision;
      for (const auto& [cat, n] : summary.rejectedPerCategory) run.rejected[cat] += n;
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

double EvaluateStage::judgingThreshold(const std::vector<Run>& runs) const {
  std::map<double, std::vector<std::string>> recorded;  // threshold -> the runs that used it
  for (const auto& run : runs)
    for (const auto& [scene, table] : run.tables) {
      auto& tags = recorded[table.threshold];
      if (tags.empty() || tags.back() != run.tag) tags.push_back(run.tag);
    }
  auto fmt = [](double t) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", t);
    return std::string(text);
  };
  if (threshold_ <= 0) {
    if (recorded.empty()) return 0.7;  // nothing to judge: the prediction stages' default
    if (recorded.size() == 1) return recorded.begin()->first;
    std::string list;
    for (const auto& [t, tags] : recorded) list += (list.empty() ? "" : ", ") + joinList(tags) + " at " + fmt(t);
    throw Error("the prediction stages were run at different thresholds (" + list +
                "): give options.threshold to judge them all at one, or run them at one");
  }
  for (const auto& run : runs) {
    if (run.tables.empty()) continue;
    const double own = run.tables.begin()->second.threshold;
    if (std::abs(own - threshold_) < 1e-12) continue;
    info("'" + run.tag + "' was predicted at threshold " + fmt(own) + "; judged at " + fmt(threshold_) +
         " (options.threshold)");
    if (threshold_ < own && run.scoresFrom >= own && !run.allScores)
      warn("'" + run.tag + "' wrote no scores below its threshold " + fmt(own) + ": judged at " + fmt(threshold_) +
           " it has only the rows from " + fmt(own) + " up (write_scores_from in its options would give the rest)");
  }
  return threshold_;
}

void EvaluateStage::process(StageContext& ctx) {
  Hasher key = ctx.keyFor("evaluation");
  std::vector<Run> runs = loadRuns(ctx, key);
  const double threshold = judgingThreshold(runs);
  const StageResult* sceneStage = nullptr;
  const StageResult* objectStage = nullptr;
  const StageResult* pairStage = nullptr;
  for (const auto& in : ctx.inputs()) {
    if (in.type == kSceneStage) sceneStage = &in;
    if (in.type == kObjectStage) objectStage = &in;
    if (in.type == kPairStage) pairStage = &in;
  }
  struct SceneFiles {
    std::string name;
    fs::path points;
    std::optional<fs::path> truth;
    std::optional<fs::path> mesh;  // the aligned scan mesh: its oriented faces tell free space
  };
  std::vector<SceneFiles> scenes;
  for (const auto& item : sceneStage->items) {
    if (!item.ok() || !matchesAny(item.name, scenes_) || !item.file("points")) continue;
    SceneFiles s{item.name, ctx.resolve(*item.file("points")), std::nullopt};
    key.text(item.name).text(item.file("points")->hash);
    if (const FileRecord* t = item.file("groundtruth")) {
      s.truth = ctx.resolve(*t);
      key.text(t->hash);
    }
    if (const FileRecord* m = item.file("mesh")) {
      s.mesh = ctx.resolve(*m);
      key.text("mesh").text(m->hash);
    }
    scenes.push_back(std::move(s));
  }
  OracleLibrary library(ctx, *objectStage, pairStage, oracle_);
  library.hash(key);
  const std::string itemKey = key.hex();
  if (ctx.reuse("evaluation", itemKey)) return;
  const Run* single = nullptr;
  for (const auto& run : runs)
    if (run.mode == "single") {
      if (single) warn("more than one single-mode prediction input; '" + single->tag + "' is the baseline");
      if (!single) single = &run;
    }
  if (!single) warn("no single-mode prediction input: no comparison with the baseline (Table I, Fig. 9)");
  // Against the baseline, per agglomerated run: the pairs' counts, added up scene by scene.
  std::vector<std::map<std::string, PairComparison>> against(runs.size());
  std::vector<BaselineCalibration> calibration(runs.size());
  const double keepFrom = std::min(threshold, rocMinScore_);

  std::vector<RunTally> tallies(runs.size());
  std::size_t judged = 0;  // predictions, and the seconds judging them took (objects and fields included)
  double judging = 0;
  std::vector<std::pair<std::string, fs::path>> files;
  std::string placesCsv = placesCsvHeader();  // every afforded place of every scene, per run
  Progress progress("[" + tag() + "] scenes", scenes.size());
  for (const auto& scene : scenes) {
    const ScenePoints stored = readScenePoints(scene.points);
    const double floorZ = floorHeight(stored.points.positions);
    std::optional<OrientedSurface> surface;
    if (scene.mesh) surface = orientedSurfaceOf(readPly(*scene.mesh));
    SceneOracle oracle(stored.points.positions, oracle_, floorZ, surface ? &*surface : nullptr);
    std::map<std::string, std::vector<Afforded>> afforded;
    if (scene.truth) {
      const SceneGroundTruth truth = readGroundTruth(*scene.truth);
      afforded = affordedPlaces(truth, surfaceTolerance_);
      oracle.setKnownTops(knownTopsOf(truth));
    }
    // This scene's rows of every run, scored at or above the lower of the thresholds.
    std::vector<std::optional<std::vector<Prediction>>> sceneRows(runs.size());
    std::vector<std::vector<Prediction>> refinedRows(runs.size());  // every one a match
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const auto table = runs[r].tables.find(scene.name);
      if (table == runs[r].tables.end()) continue;
      std::vector<Prediction>& rows = sceneRows[r].emplace();
      forEachPrediction(table->second.path, [&](const Prediction& p) {
        runs[r].allScores |= p.score < table->second.threshold;
        if (p.score >= keepFrom) rows.push_back(p);
      });
      if (table->second.refined)
        forEachPrediction(*table->second.refined, [&](const Prediction& p) {
          if (p.score >= threshold) refinedRows[r].push_back(p);
        });
    }
    const std::size_t baselineIndex = single ? std::size_t(single - runs.data()) : runs.size();
    for (std::size_t r = 0; r < runs.size(); ++r) {
      if (!sceneRows[r]) continue;
      const std::vector<Prediction>& rows = *sceneRows[r];
      if (single && runs[r].mode == "agglomerated" && sceneRows[baselineIndex])
        for (auto& c : compareWithBaseline(rows, *sceneRows[baselineIndex], threshold)) {
          auto [it, fresh] = against[r].emplace(c.pair, c);
          if (!fresh) it->second.byPair += c.byPair, it->second.byOrientation += c.byOrientation;
        }
      if (single && runs[r].mode == "agglomerated" && sceneRows[baselineIndex])
        calibration[r].add(rows, *sceneRows[baselineIndex], threshold);
      const auto started = std::chrono::steady_clock::now();
      PlaceCounts reached = emptyCounts(afforded);
      const std::string csv =
          judgeRun(oracle, library, rows, afforded, floorZ, threshold, runs[r].allScores, false, tallies[r], reached);
      const bool refines = bool(runs[r].tables.at(scene.name).refined);
      const std::string refinedCsv = refines ? judgeRun(oracle, library, refinedRows[r], afforded, floorZ, threshold,
                                                        false, true, tallies[r], reached)
                                             : std::string();
      for (const auto& [cat, counts] : reached) {
        tallies[r].surfaces[cat].first +=
            std::size_t(std::count_if(counts.begin(), counts.end(), [](const PlaceCount& c) { return c.valid > 0; }));
        tallies[r].surfaces[cat].second += counts.size();
      }
      addPlaceCounts(runs[r].tag, scene.name, afforded, reached, tallies[r].byModel, placesCsv);
      judged += rows.size() + refinedRows[r].size();
      judging += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      const fs::path out = ctx.dir() / "oracle" / runs[r].tag / (scene.name + ".csv");
      fs::create_directories(out.parent_path());
      writeFileAtomic(out, csv);
      files.emplace_back("oracle_" + runs[r].tag + "_" + scene.name, out);
      if (refines) {
        const fs::path refinedOut = ctx.dir() / "oracle" / runs[r].tag / (scene.name + "_refined.csv");
        writeFileAtomic(refinedOut, refinedCsv);
        files.emplace_back("oracle_" + runs[r].tag + "_" + scene.name + "_refined", refinedOut);
      }
    }
    progress.advance();
  }

  std::vector<BaselineResult> baseline;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (!single || runs[r].mode != "agglomerated") continue;
    BaselineResult result{runs[r].tag,
                          runs[r].cellSize.value_or(0),
                          {},
                          std::move(calibration[r]),
                          std::max(runs[r].scoresFrom, keepFrom),
                          threshold};
    for (auto& [pair, c] : against[r]) result.pairs.push_back(std::move(c));
    baseline.push_back(std::move(result));
  }
  std::sort(baseline.begin(), baseline.end(),
            [](const BaselineResult& x, const BaselineResult& y) { return x.cellSize < y.cellSize; });

  std::vector<RocResult> rocs;
  json summary = {{"threshold", threshold}, {"scenes", scenes.size()}, {"runs", json::object()}};
  for (std::size_t r = 0; r < runs.size(); ++r)
    summary["runs"][runs[r].tag] =
        runSummary(runs[r].tag, runs[r].mode, runs[r].cellSize, runs[r].allScores, tallies[r], threshold,
                   std::max(runs[r].scoresFrom, keepFrom), runs[r].collisionTest, runs[r].rejected, rocs);
  for (const auto& b : baseline) {
    const CategoryTable t = categoryTable(b.pairs, false);
    json cats = json::object();
    for (const auto& [cat, s] : t.categories)
      cats[cat] = {{"tp", s.pooled.tp},
                   {"fp", s.pooled.fp},
                   {"fn", s.pooled.fn},
                   {"precision", formatMeasure(s.pooled.precision())},
                   {"recall", formatMeasure(s.pooled.recall())},
                   {"f1", formatMeasure(s.pooled.f1())}};
    summary["runs"][b.run]["against_baseline"] = {{"baseline", single->tag},
                                                  {"categories", cats},
                                                  {"pooled",
                                                   {{"precision", formatMeasure(t.overall.pooled.precision())},
                                                    {"recall", formatMeasure(t.overall.pooled.recall())},
                                                    {"f1", formatMeasure(t.overall.pooled.f1())}}},
                                                  {"mean_of_categories",
                                                   {{"precision", formatMeasure(t.categoryMeanPrecision)},
                                                    {"recall", formatMeasure(t.categoryMeanRecall)},
                                                    {"f1", formatMeasure(t.categoryMeanF1)}}},
                                                  {"calibrated", calibratedJson(b)}};
  }
  // Pairs whose own training pose the oracle rejects: none of their predictions can be judged valid.
  summary["training_poses_rejected"] = json::object();
  for (const auto& [pair, why] : library.rejectedTrainingPoses()) {
    summary["training_poses_rejected"][pair] = why;
    warn("pair '" + pair + "': the oracle rejects its own training pose against its scene object (" + why +
         "): its predictions cannot be judged valid even where it is afforded");
  }
  const std::vector<std::pair<std::string, std::string>> tables = {
      {"metrics.csv", metricsCsv(baseline)},         {"fig9.csv", fig9Csv(baseline)},
      {"table_1.md", table1Markdown(baseline)},      {"roc.csv", rocCsv(rocs)},
      {"calibration.csv", calibrationCsv(baseline)}, {"places.csv", placesCsv}};
  for (const auto& [name, text] : tables) {
    writeFileAtomic(ctx.dir() / name, text);
    files.emplace_back(name, ctx.dir() / name);
  }
  writeFileAtomic(ctx.dir() / "summary.json", summary.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  files.emplace_back("summary", ctx.dir() / "summary.json");
  ctx.done("evaluation", itemKey, files);
  char rate[160];
  std::snprintf(rate, sizeof rate, "judged %zu predictions in %.1f s (%.0f per second)", judged, judging,
                judging > 0 ? double(judged) / judging : 0.0);
  info(rate);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const auto all = tallies[r].byCategory.find("all");
    std::string line = runs[r].tag + ": ";
    for (const auto& [cat, tally] : tallies[r].byCategory)
      if (cat != "all")
        line += cat + " " + std::to_string(tally.valid) + "/" + std::to_string(tally.judged) + " valid, ";
    for (const auto& [cat, tally] : tallies[r].refined)
      if (cat != "all")
        line +=
            "of them refined " + cat + " " + std::to_string(tally.valid) + "/" + std::to_string(tally.judged) + ", ";
    const auto rejected = runs[r].rejected.find("all");
    info(line +
         (all == tallies[r].byCategory.end()
              ? std::string("no predictions")
              : std::to_string(all->second.valid) + "/" + std::to_string(all->second.judged) + " in all") +
         (runs[r].collisionTest ? "; " + std::to_string(rejected == runs[r].rejected.end() ? 0 : rejected->second) +
                                      " matches rejected by the collision test"
                                : std::string()));
  }
}

}  // namespace aff
