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
#include "stages/evaluate/judging.h"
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

json tallyJson(const Tally& t) {
  return {{"predictions", t.judged},
          {"valid", t.valid},
          {"precision", t.judged ? json(double(t.valid) / double(t.judged)) : json()},
          {"reasons", t.reasons}};
}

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
  for (const auto& [cat, tally] : t.byCategory) oracleJson[cat] = tallyJson(tally);
  for (const auto& [cat, tally] : t.refined) refinedJson[cat] = tallyJson(tally);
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
          {"place_above_floor", tallyJson(t.placeAboveFloor)},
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

// A scene of the scene stage that the evaluation covers.
struct EvaluateStage::Scene {
  std::string name;
  fs::path points;
  std::optional<fs::path> truth;
  std::optional<fs::path> mesh;  // the aligned scan mesh: its oriented faces tell free space
};

// What judging the scenes adds up, per run (in the order of the runs).
struct EvaluateStage::Totals {
  explicit Totals(std::size_t runs) : against(runs), calibration(runs), tallies(runs) {}
  std::vector<std::map<std::string, PairComparison>> against;  // agglomerated runs: the pairs against the baseline
  std::vector<BaselineCalibration> calibration;
  std::vector<RunTally> tallies;
  std::size_t judged = 0;  // predictions, and the seconds judging them took (objects and fields included)
  double judging = 0;
  std::vector<std::pair<std::string, fs::path>> files;
  std::string placesCsv = placesCsvHeader();  // every afforded place of every scene, per run
};

std::vector<EvaluateStage::Scene> EvaluateStage::gatherScenes(StageContext& ctx, Hasher& key) const {
  const StageResult* sceneStage = nullptr;
  for (const auto& in : ctx.inputs())
    if (in.type == kSceneStage) sceneStage = &in;
  std::vector<Scene> scenes;
  for (const auto& item : sceneStage->items) {
    if (!item.ok() || !matchesAny(item.name, scenes_) || !item.file("points")) continue;
    Scene s{item.name, ctx.resolve(*item.file("points")), std::nullopt, std::nullopt};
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
  return scenes;
}

const EvaluateStage::Run* EvaluateStage::baselineOf(const std::vector<Run>& runs) const {
  const Run* single = nullptr;
  for (const auto& run : runs)
    if (run.mode == "single") {
      if (single) warn("more than one single-mode prediction input; '" + single->tag + "' is the baseline");
      if (!single) single = &run;
    }
  if (!single) warn("no single-mode prediction input: no comparison with the baseline (Table I, Fig. 9)");
  return single;
}

void EvaluateStage::process(StageContext& ctx) {
  Hasher key = ctx.keyFor("evaluation");
  std::vector<Run> runs = loadRuns(ctx, key);
  const double threshold = judgingThreshold(runs);
  const std::vector<Scene> scenes = gatherScenes(ctx, key);
  const StageResult* objectStage = nullptr;
  const StageResult* pairStage = nullptr;
  for (const auto& in : ctx.inputs()) {
    if (in.type == kObjectStage) objectStage = &in;
    if (in.type == kPairStage) pairStage = &in;
  }
  OracleLibrary library(ctx, *objectStage, pairStage, oracle_);
  library.hash(key);
  const std::string itemKey = key.hex();
  if (ctx.reuse("evaluation", itemKey)) return;
  const Run* single = baselineOf(runs);
  const double keepFrom = std::min(threshold, rocMinScore_);
  Totals totals(runs.size());
  Progress progress("[" + tag() + "] scenes", scenes.size());
  for (const auto& scene : scenes) {
    judgeScene(ctx, scene, runs, single, threshold, keepFrom, library, totals);
    progress.advance();
  }
  writeResults(ctx, runs, single, threshold, keepFrom, scenes.size(), library, totals);
  ctx.done("evaluation", itemKey, totals.files);
  logTallies(runs, totals);
}

void EvaluateStage::readSceneRows(const std::string& scene, std::vector<Run>& runs, double threshold, double keepFrom,
                                  std::vector<std::optional<std::vector<Prediction>>>& rows,
                                  std::vector<std::vector<Prediction>>& refined) const {
  rows.assign(runs.size(), std::nullopt);
  refined.assign(runs.size(), {});
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const auto table = runs[r].tables.find(scene);
    if (table == runs[r].tables.end()) continue;
    std::vector<Prediction>& kept = rows[r].emplace();
    forEachPrediction(table->second.path, [&](const Prediction& p) {
      runs[r].allScores |= p.score < table->second.threshold;
      if (p.score >= keepFrom) kept.push_back(p);
    });
    if (table->second.refined)
      forEachPrediction(*table->second.refined, [&](const Prediction& p) {
        if (p.score >= threshold) refined[r].push_back(p);
      });
  }
}

void EvaluateStage::judgeScene(StageContext& ctx, const Scene& scene, std::vector<Run>& runs, const Run* single,
                               double threshold, double keepFrom, OracleLibrary& library, Totals& totals) const {
  const ScenePoints stored = readScenePoints(scene.points);
  const double floorZ = floorHeight(stored.points.positions);
  std::optional<OrientedSurface> surface;
  if (scene.mesh) surface = orientedSurfaceOf(readPly(*scene.mesh));
  SceneOracle oracle(stored.points.positions, oracle_, floorZ, surface ? &*surface : nullptr);
  std::map<std::string, std::vector<AffordedPlace>> afforded;
  if (scene.truth) {
    const SceneGroundTruth truth = readGroundTruth(*scene.truth);
    afforded = affordedPlaces(truth, surfaceTolerance_);
    oracle.setKnownTops(knownTopsOf(truth));
  }
  // This scene's rows of every run, scored at or above the lower of the thresholds.
  std::vector<std::optional<std::vector<Prediction>>> sceneRows;
  std::vector<std::vector<Prediction>> refinedRows;  // every one a match
  readSceneRows(scene.name, runs, threshold, keepFrom, sceneRows, refinedRows);
  const std::size_t baselineIndex = single ? std::size_t(single - runs.data()) : runs.size();
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (!sceneRows[r]) continue;
    const std::vector<Prediction>& rows = *sceneRows[r];
    if (single && runs[r].mode == "agglomerated" && sceneRows[baselineIndex]) {
      for (auto& c : compareWithBaseline(rows, *sceneRows[baselineIndex], threshold)) {
        auto [it, fresh] = totals.against[r].emplace(c.pair, c);
        if (!fresh) it->second.byPair += c.byPair, it->second.byOrientation += c.byOrientation;
      }
      totals.calibration[r].add(rows, *sceneRows[baselineIndex], threshold);
    }
    const auto started = std::chrono::steady_clock::now();
    RunTally& tally = totals.tallies[r];
    PlaceCounts reached = emptyCounts(afforded);
    const std::string csv =
        judgeRun(oracle, library, rows, afforded, floorZ, threshold, runs[r].allScores, false, tally, reached);
    const bool refines = bool(runs[r].tables.at(scene.name).refined);
    const std::string refinedCsv =
        refines ? judgeRun(oracle, library, refinedRows[r], afforded, floorZ, threshold, false, true, tally, reached)
                : std::string();
    for (const auto& [cat, counts] : reached) {
      tally.surfaces[cat].first +=
          std::size_t(std::count_if(counts.begin(), counts.end(), [](const PlaceCount& c) { return c.valid > 0; }));
      tally.surfaces[cat].second += counts.size();
    }
    addPlaceCounts(runs[r].tag, scene.name, afforded, reached, tally.byModel, totals.placesCsv);
    totals.judged += rows.size() + refinedRows[r].size();
    totals.judging += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const fs::path out = ctx.dir() / "oracle" / runs[r].tag / (scene.name + ".csv");
    fs::create_directories(out.parent_path());
    writeFileAtomic(out, csv);
    totals.files.emplace_back("oracle_" + runs[r].tag + "_" + scene.name, out);
    if (refines) {
      const fs::path refinedOut = ctx.dir() / "oracle" / runs[r].tag / (scene.name + "_refined.csv");
      writeFileAtomic(refinedOut, refinedCsv);
      totals.files.emplace_back("oracle_" + runs[r].tag + "_" + scene.name + "_refined", refinedOut);
    }
  }
}

namespace {

// The against_baseline part of an agglomerated run's summary.
json againstBaselineJson(const BaselineResult& b, const std::string& baseline) {
  const CategoryTable t = categoryTable(b.pairs, false);
  json cats = json::object();
  for (const auto& [cat, s] : t.categories)
    cats[cat] = {{"tp", s.pooled.tp},
                 {"fp", s.pooled.fp},
                 {"fn", s.pooled.fn},
                 {"precision", formatMeasure(s.pooled.precision())},
                 {"recall", formatMeasure(s.pooled.recall())},
                 {"f1", formatMeasure(s.pooled.f1())}};
  return {{"baseline", baseline},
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

}  // namespace

void EvaluateStage::writeResults(StageContext& ctx, std::vector<Run>& runs, const Run* single, double threshold,
                                 double keepFrom, std::size_t sceneCount, const OracleLibrary& library,
                                 Totals& totals) const {
  std::vector<BaselineResult> baseline;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (!single || runs[r].mode != "agglomerated") continue;
    BaselineResult result{runs[r].tag,
                          runs[r].cellSize.value_or(0),
                          {},
                          std::move(totals.calibration[r]),
                          std::max(runs[r].scoresFrom, keepFrom),
                          threshold};
    for (auto& [pair, c] : totals.against[r]) result.pairs.push_back(std::move(c));
    baseline.push_back(std::move(result));
  }
  std::sort(baseline.begin(), baseline.end(),
            [](const BaselineResult& x, const BaselineResult& y) { return x.cellSize < y.cellSize; });
  std::vector<RocResult> rocs;
  json summary = {{"threshold", threshold}, {"scenes", sceneCount}, {"runs", json::object()}};
  for (std::size_t r = 0; r < runs.size(); ++r)
    summary["runs"][runs[r].tag] =
        runSummary(runs[r].tag, runs[r].mode, runs[r].cellSize, runs[r].allScores, totals.tallies[r], threshold,
                   std::max(runs[r].scoresFrom, keepFrom), runs[r].collisionTest, runs[r].rejected, rocs);
  for (const auto& b : baseline) summary["runs"][b.run]["against_baseline"] = againstBaselineJson(b, single->tag);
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
      {"calibration.csv", calibrationCsv(baseline)}, {"places.csv", totals.placesCsv}};
  for (const auto& [name, text] : tables) {
    writeFileAtomic(ctx.dir() / name, text);
    totals.files.emplace_back(name, ctx.dir() / name);
  }
  writeFileAtomic(ctx.dir() / "summary.json", summary.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  totals.files.emplace_back("summary", ctx.dir() / "summary.json");
}

void EvaluateStage::logTallies(const std::vector<Run>& runs, const Totals& totals) const {
  char rate[160];
  std::snprintf(rate, sizeof rate, "judged %zu predictions in %.1f s (%.0f per second)", totals.judged, totals.judging,
                totals.judging > 0 ? double(totals.judged) / totals.judging : 0.0);
  info(rate);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const RunTally& tally = totals.tallies[r];
    const auto all = tally.byCategory.find("all");
    std::string line = runs[r].tag + ": ";
    for (const auto& [cat, t] : tally.byCategory)
      if (cat != "all") line += cat + " " + std::to_string(t.valid) + "/" + std::to_string(t.judged) + " valid, ";
    for (const auto& [cat, t] : tally.refined)
      if (cat != "all")
        line += "of them refined " + cat + " " + std::to_string(t.valid) + "/" + std::to_string(t.judged) + ", ";
    const auto rejected = runs[r].rejected.find("all");
    info(line +
         (all == tally.byCategory.end()
              ? std::string("no predictions")
              : std::to_string(all->second.valid) + "/" + std::to_string(all->second.judged) + " in all") +
         (runs[r].collisionTest ? "; " + std::to_string(rejected == runs[r].rejected.end() ? 0 : rejected->second) +
                                      " matches rejected by the collision test"
                                : std::string()));
  }
}

}  // namespace aff
