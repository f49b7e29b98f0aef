#include "stages/predict/predict_stage.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>

#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "pipeline/core/error.h"
#include "pipeline/core/names.h"
#include "pipeline/core/parallel.h"
#include "pipeline/engine/progress.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/descriptor_io.h"
#include "pipeline/io/ply.h"
#include "pipeline/io/prediction_summary_json.h"
#include "pipeline/io/predictions_csv.h"
#include "pipeline/io/vdb_store.h"
#include "pipeline/spatial/point_box_index.h"
#include "stages/predict/predictor.h"

namespace aff {
namespace fs = std::filesystem;

namespace {

const char* kSceneStage = "readers.scannet";
const char* kAgglomerateStage = "agglomerate.descriptors";
const char* kTrainStage = "train.interaction";
const char* kObjectStage = "assets.objects";

}  // namespace

// What every scene is scored with: one compiled model (agglomerated) or one per pair (single).
struct PredictStage::Model {
  std::vector<PredictorModel> models;
  std::vector<AgglomeratedPair> pairs;  // all pairs, in slot order
  std::vector<std::uint32_t> slotOffset;
  std::uint32_t slots = 0;
  float searchRadius = 0;
  std::unique_ptr<CollisionFilter> collision;  // null: no collision test
  std::vector<PairSlots> where;                // per pair: which model scores it, and its slots there
  std::vector<bool> refined;                   // per pair: its near misses are refined (refine)
  bool refines = false;                        // any pair's
  std::size_t centroids = 0, keypoints = 0;    // over all models, for reports
};

StageInfo PredictStage::registration() {
  return {"predict.affordances",
          "Scores every pair and orientation at random test points of each scene (agglomerated or one pair at a "
          "time) and writes the matches with the query object's pose",
          true, 2, [] { return std::make_unique<PredictStage>(); }};
}

void PredictStage::declareOptions(OptionTable& o) {
  o.add("mode", &mode_, "agglomerated",
        "agglomerated: one pass of the agglomerated descriptor (input: an agglomerate.descriptors stage); single: "
        "the baseline, every pair's own keypoints one pair after another (input: a train.interaction stage).")
      .oneOf({"agglomerated", "single"});
  o.add("cell_size", &cellSize_, 0.01, "Which agglomerated descriptor to use, by its cell size e in metres.")
      .atLeast(0.0005)
      .atMost(0.1);
  o.add("pairs", &pairs_, {}, "single mode: pair names or shell globs; empty: every trained pair.");
  o.add("test_fraction", &testFraction_, 0.01,
        "Fraction of the scene's points drawn (seeded, uniformly) as test points (the authors: 1 %).")
      .greaterThan(0)
      .atMost(1);
  o.add("test_points", &testPoints_, 0, "If > 0: draw this many test points instead of test_fraction.")
      .atLeast(0)
      .atMost(100000000);
  o.add("threshold", &threshold_, 0.7,
        "Score at or above which a (pair, orientation) is afforded (the paper's human-validated 0.7; the authors' "
        "code ships 0.5).")
      .atLeast(0)
      .atMost(1);
  score_.declare(o);
  o.add("search_region", &searchRegion_, "reach",
        "reach: the search region is the larger of search_radius_scale x the largest query diagonal and 1.1 x the "
        "farthest scene point any keypoint expects (centroid plus provenance), so that no keypoint is scored "
        "against a nearer point than the one it needs (Sit's feet on the floor lie a metre from the seat); "
        "diagonal: search_radius_scale x the largest query diagonal alone (the authors' code).")
      .oneOf({"reach", "diagonal"});
  collision_.declare(o);
  refine_.declare(o);
  o.add("backend", &backend_, "delaunay",
        "Nearest-neighbour search for the test vectors, all exact: delaunay (a walk on the scene's Delaunay graph "
        "from the previous answer, Embree point queries where the answer lies outside the search region; the "
        "fastest), embree (Embree point queries throughout), brute_force (the reference; slow) or kdtree "
        "(nanoflann, the authors' scheme: a tree over the search region per test point).")
      .oneOf({"delaunay", "embree", "brute_force", "kdtree"});
  o.add("write_all_scores", &writeAllScores_, false,
        "Write every (test point, pair, orientation) score to the CSV, not only those at or above the threshold "
        "(for ROC curves; large, and about 3x slower: without it, a pair and orientation is abandoned at a test "
        "point as soon as it cannot reach the threshold, and centroids no live one needs are not searched).");
  o.add("write_scores_from", &writeFrom_, 1.0,
        "Also write the scores at or above this that miss the threshold (for ROC curves over the range, at a "
        "fraction of write_all_scores' size and time); 1: only the matches.")
      .atLeast(0)
      .atMost(1);
  o.add("scenes", &scenes_, {}, "Scene names or shell globs; empty: every scene of the input.").selectsItems();
}

void PredictStage::checkOptions(StageCheck& check) {
  int scenes = 0, agglomerated = 0, trained = 0, objects = 0;
  for (const auto& t : check.inputTypes()) {
    if (t == kSceneStage)
      ++scenes;
    else if (t == kObjectStage)
      ++objects;
    else if (t == kAgglomerateStage)
      ++agglomerated;
    else if (t == kTrainStage)
      ++trained;
    else
      check.inputError("a " + t + " stage is not an input of predict.affordances (allowed: " + kSceneStage + ", " +
                       kAgglomerateStage + ", " + kTrainStage + ", " + kObjectStage + ")");
  }
  if (scenes != 1)
    check.inputError(std::string("needs exactly one ") + kSceneStage + " input (got " + std::to_string(scenes) + ")");
  if (mode_ == "agglomerated" && agglomerated != 1)
    check.error("mode", std::string("'agglomerated' needs exactly one ") + kAgglomerateStage + " input (got " +
                            std::to_string(agglomerated) + ")");
  if (mode_ == "single" && trained != 1)
    check.error("mode", std::string("'single' needs exactly one ") + kTrainStage + " input (got " +
                            std::to_string(trained) + ")");
  if (collision_.enabled && objects != 1)
    check.error("collision", std::string("true needs exactly one ") + kObjectStage +
                                 " input, the query objects' meshes (got " + std::to_string(objects) +
                                 "); add it to inputs, or set collision: false for the paper's method");
  if (mode_ == "agglomerated" && check.given("pairs"))
    check.error("pairs", "applies to mode 'single' only; choose the agglomerated pairs in the agglomerate stage");
}

namespace {

// The collision test's query meshes (one per distinct query object of the pairs), from the
// assets.objects input.
void loadCollisionTest(StageContext& ctx, PredictStage::Model& model, const CollisionOptions& options) {
  const StageResult* objects = nullptr;
  for (const auto& in : ctx.inputs())
    if (in.type == kObjectStage) objects = &in;
  if (!objects) throw Error("collision: no assets.objects input");
  std::vector<std::string> names;
  for (const auto& p : model.pairs)
    if (std::find(names.begin(), names.end(), p.query) == names.end()) names.push_back(p.query);
  std::vector<Mesh> meshes(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const ItemRecord* item = objects->item(names[i]);
    if (!item || !item->ok() || !item->file("mesh"))
      throw Error("collision: query object '" + names[i] + "' is not in the output of stage '" + objects->tag + "'");
    meshes[i] = readPly(ctx.resolve(*item->file("mesh")));
  }
  std::vector<const Mesh*> perPair;
  for (const auto& p : model.pairs)
    perPair.push_back(&meshes[std::size_t(std::find(names.begin(), names.end(), p.query) - names.begin())]);
  model.collision = std::make_unique<CollisionFilter>(model.pairs, perPair, options);
}

}  // namespace

PredictStage::Model PredictStage::loadModel(StageContext& ctx) const {
  const ScoreOptions& score = score_;
  Model model;
  for (const auto& in : ctx.inputs()) {
    if (mode_ == "agglomerated" && in.type == kAgglomerateStage) {
      const std::string name = agglomeratedName(cellSize_);
      const ItemRecord* item = in.item(name);
      if (!item || !item->ok() || !item->file("agglomerated")) {
        std::vector<std::string> have;
        for (const auto& i : in.items)
          if (const auto e = cellSizeOfAgglomeratedName(i.name); i.ok() && e)
            have.push_back(std::to_string(*e).substr(0, 6));
        throw Error("cell_size " + std::to_string(cellSize_).substr(0, 6) + ": stage '" + in.tag +
                    "' has no agglomerated descriptor of that cell size (it has: " +
                    (have.empty() ? std::string("none") : joinList(have)) + ")");
      }
      const AgglomeratedDescriptor d = readAgglomerated(ctx.resolve(*item->file("agglomerated")));
      model.models.push_back(compileAgglomerated(d, score));
      model.pairs = model.models.back().pairs;
      model.searchRadius = model.models.back().searchRadius;
    }
    if (mode_ == "single" && in.type == kTrainStage) {
      std::vector<Descriptor> ds;
      for (const auto& item : in.items)
        if (item.ok() && item.file("descriptor") && matchesAny(item.name, pairs_)) {
          ds.push_back(readDescriptor(ctx.resolve(*item.file("descriptor"))));
        }
      if (ds.empty())
        throw Error("no trained descriptor matches pairs " + joinList(pairs_) + " (input '" + in.tag + "')");
      // One search region for every pair, as in the agglomerated mode, so the two differ only in
      // the agglomeration.
      double diagonal = 0;
      for (const auto& d : ds) diagonal = std::max(diagonal, d.queryDiagonal);
      for (const auto& d : ds) {
        model.models.push_back(compileSingle(d, score, float(score.radiusScale * diagonal)));
        model.pairs.push_back(model.models.back().pairs.at(0));
      }
      model.searchRadius = float(score.radiusScale * diagonal);
    }
  }
  if (searchRegion_ == "reach") {
    // One region for every pair and both modes (as the diagonal's), reaching the farthest keypoint.
    float reach = 0;
    for (const auto& m : model.models)
      for (const SearchReach& r : searchReachOf(m)) reach = std::max(reach, r.reach);
    model.searchRadius = std::max(model.searchRadius, 1.1f * reach);
    for (auto& m : model.models) m.searchRadius = model.searchRadius;
  }
  for (std::size_t p = 0; p < model.pairs.size(); ++p) {
    model.slotOffset.push_back(model.slots);
    model.slots += std::uint32_t(model.pairs[p].orientations);
    const bool single = model.models.size() > 1;
    model.where.push_back({single ? p : 0, single ? 0 : model.slotOffset[p], model.pairs[p].orientations});
    model.refined.push_back(matchesAny(model.pairs[p].name, refine_.pairs) && !refine_.pairs.empty());
    model.refines = model.refines || model.refined.back();
  }
  if (collision_.enabled) loadCollisionTest(ctx, model, collision_);
  // A keypoint whose scene point lies beyond the search region can never match: say so, with the
  // scale that would reach it (a Fill pair's outlet keypoints, for instance, beside small queries).
  for (const auto& m : model.models)
    for (const SearchReach& r : searchReachOf(m))
      if (r.beyond > 0.05) {
        char line[400];
        std::snprintf(line, sizeof line,
                      "pair '%s': %.0f %% of its keypoint weight expects scene points up to %.3f m from the test "
                      "point, beyond the search region (%.3f m); search_radius_scale %.2f or more reaches them",
                      r.pair.c_str(), 100 * r.beyond, double(r.reach), double(model.searchRadius),
                      std::ceil(100 * score.radiusScale * double(r.reach) / double(model.searchRadius)) / 100);
        warn(line);
      }
  for (const auto& m : model.models) model.centroids += m.centroids.size(), model.keypoints += m.keypoints();
  return model;
}

std::string PredictStage::modelKey(const StageContext& ctx) const {
  Hasher h = ctx.keyFor("descriptors");
  for (const auto& in : ctx.inputs()) {
    if (mode_ == "agglomerated" && in.type == kAgglomerateStage)
      if (const ItemRecord* item = in.item(agglomeratedName(cellSize_));
          item && item->ok() && item->file("agglomerated"))
        h.text(item->file("agglomerated")->hash);
    if (mode_ == "single" && in.type == kTrainStage)
      for (const auto& item : in.items)
        if (item.ok() && item.file("descriptor") && matchesAny(item.name, pairs_))
          h.text(item.name).text(item.file("descriptor")->hash);
    if (collision_.enabled && in.type == kObjectStage)
      for (const auto& item : in.items)
        if (item.ok() && item.file("mesh")) h.text(item.name).text(item.file("mesh")->hash);
  }
  return h.hex();
}

void PredictStage::process(StageContext& ctx) {
  const std::string modelHash = modelKey(ctx);
  struct SceneItem {
    std::string name, points, key;
  };
  std::vector<SceneItem> scenes;
  for (const auto& in : ctx.inputs()) {
    if (in.type != kSceneStage) continue;
    for (const auto& item : in.items) {
      if (!item.ok() || !matchesAny(item.name, scenes_)) continue;
      const FileRecord* points = item.file("points");
      if (!points) {
        ctx.fail(item.name, "input '" + in.tag + "' has no points file for this scene");
        continue;
      }
      scenes.push_back(
          {item.name, ctx.resolve(*points).string(), ctx.keyFor(item.name).text(points->hash).text(modelHash).hex()});
    }
  }
  for (const auto& p : scenes_)
    if (std::none_of(scenes.begin(), scenes.end(), [&](const SceneItem& s) { return matchesAny(s.name, {p}); }))
      ctx.fail(p, "scenes: '" + p + "' matches no scene of the input stage");
  // The model (descriptors, collision fields: seconds to build) only when a scene needs it.
  std::vector<SceneItem> todo;
  for (auto& s : ctx.shardOf(std::move(scenes)))
    if (!ctx.reuse(s.name, s.key)) todo.push_back(std::move(s));
  if (todo.empty()) return;
  const Model model = loadModel(ctx);
  info(std::to_string(model.pairs.size()) + " pairs, " + std::to_string(model.centroids) + " centroids holding " +
       std::to_string(model.keypoints) + " keypoints, search radius " +
       std::to_string(model.searchRadius).substr(0, 5) + " m");
  fs::create_directories(ctx.dir() / "timings");
  for (const auto& s : todo) ctx.guard(s.name, [&] { predictScene(ctx, model, s.name, s.points, s.key); });
}

namespace {

// The TBB body that scores a range of test points (in spatial order) with one compiled model into
// its slots of the scores table; each test point is scored on its own, so any thread count and any
// split give the same numbers.
struct ScoreRange {
  const PredictorModel& model;
  const TestVectorSearch& search;
  const std::vector<Vec3f>& points;
  const std::vector<std::uint32_t>& tests;
  const std::vector<std::uint32_t>& order;
  std::uint32_t slots, offset;  // the table's row width; the model's first slot in it
  float abandonBelow;
  const float* thresholds;  // per slot of the table instead of abandonBelow, or null
  float* scores;
  tbb::enumerable_thread_specific<ScoreScratch>& scratch;
  Progress& progress;

  void operator()(const tbb::blocked_range<std::size_t>& r) const {
    ScoreScratch& s = scratch.local();
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      const std::size_t i = order[k];
      scoreTestPoint(model, search, points[tests[i]], tests[i], s, scores + i * slots + offset, abandonBelow,
                     thresholds ? thresholds + offset : nullptr);
    }
    progress.advance(r.size());
  }
};

}  // namespace

std::vector<double> PredictStage::scoreScene(const Model& model, const TestVectorSearch& search,
                                             const std::vector<Vec3f>& points, const std::vector<std::uint32_t>& tests,
                                             std::vector<float>& scores, const std::string& scene) const {
  scores.assign(tests.size() * model.slots, 0.f);
  // Only the scores at or above the threshold are written, unless all are asked for: the others
  // may be abandoned as soon as they cannot reach it.
  const float abandonBelow = writeAllScores_ ? 0.f : float(std::min(threshold_, writeFrom_));
  // The refined pairs' near misses, down to refine_margin under the threshold, are kept: they seed
  // the refinement.
  std::vector<float> thresholds;
  const float nearMiss = refine_.from(threshold_);
  if (model.refines && abandonBelow > nearMiss) {
    thresholds.assign(model.slots, abandonBelow);
    for (std::size_t p = 0; p < model.pairs.size(); ++p)
      if (model.refined[p])
        std::fill_n(thresholds.begin() + model.slotOffset[p], model.pairs[p].orientations, nearMiss);
  }
  const std::vector<std::uint32_t> order = spatialOrder(points, tests);
  tbb::enumerable_thread_specific<ScoreScratch> scratch;
  std::vector<double> secondsPerModel;
  Progress progress("[" + tag() + "] " + scene + " test points", tests.size() * model.models.size());
  for (std::size_t m = 0; m < model.models.size(); ++m) {
    const std::uint32_t offset = model.models.size() == 1 ? 0 : model.slotOffset[m];
    const auto start = std::chrono::steady_clock::now();
    // Grain 4: a test point costs milliseconds, so small chunks balance the threads at no cost.
    parallelFor(tbb::blocked_range<std::size_t>(0, tests.size(), 4),
                ScoreRange{model.models[m], search, points, tests, order, model.slots, offset, abandonBelow,
                           thresholds.empty() ? nullptr : thresholds.data(), scores.data(), scratch, progress});
    secondsPerModel.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  progress.finish();
  return secondsPerModel;
}

PredictStage::SceneCounts PredictStage::writeSceneOutputs(StageContext& ctx, const Model& model,
                                                          const std::string& scene, const std::vector<Vec3f>& points,
                                                          const std::vector<std::uint32_t>& tests,
                                                          const std::vector<float>& scores, SceneCounts counts,
                                                          std::vector<std::pair<std::string, fs::path>>& files) const {
  // The CSV rows in (test point, pair, orientation) order.
  std::string csv = predictionsCsvHeader();
  Prediction row;
  row.scene = scene;
  auto fill = [&](std::size_t test, std::uint32_t point, std::size_t p, int o, float score) {
    const AgglomeratedPair& pair = model.pairs[p];
    row.testPoint = test;
    row.pointIndex = point;
    row.position = points[point].cast<double>();
    row.pair = pair.name;
    row.category = pair.category;
    row.orientation = o;
    row.angle = 360.0 * o / pair.orientations;
    row.score = score;
    row.pose = predictedPose(pair, o, points[point]);
  };
  std::map<std::string, std::size_t> perCategory, perPair;
  Mesh ply;
  for (std::size_t i = 0; i < tests.size(); ++i) {
    const Vec3f& t = points[tests[i]];
    float best = -1;
    std::string bestCategory;
    for (std::size_t p = 0; p < model.pairs.size(); ++p) {
      const AgglomeratedPair& pair = model.pairs[p];
      for (int o = 0; o < pair.orientations; ++o) {
        const float s = scores[i * model.slots + model.slotOffset[p] + std::uint32_t(o)];
        if (s == kCollides) continue;  // rejected by the collision test: not written, counted
        const bool match = s >= float(threshold_);
        if (match) {
          ++counts.matches;
          ++perCategory[pair.category];
          ++perPair[pair.name];
          if (s > best) best = s, bestCategory = pair.category;
        }
        if (!match && !writeAllScores_ && !(s >= float(writeFrom_))) continue;
        fill(i, tests[i], p, o, s);
        appendPredictionRow(csv, row);
      }
    }
    ply.positions.push_back(t);
    ply.colors.push_back(best >= 0 ? categoryColour(bestCategory) : Rgba8{128, 128, 128, 255});
    if (best >= 0) ++counts.pointsWithMatch;
  }
  const fs::path csvPath = ctx.dir() / (scene + ".csv"), plyPath = ctx.dir() / (scene + "_predictions.ply"),
                 jsonPath = ctx.dir() / (scene + ".json");
  writeFileAtomic(csvPath, csv);
  writePly(plyPath, ply);
  std::map<std::string, std::size_t> refinedPerCategory;
  if (model.refines) {
    std::string refined = predictionsCsvHeader();
    for (const RefinedMatch& m : counts.refined.matches) {
      fill(m.seed, m.point, m.pair, m.orientation, m.score);
      appendPredictionRow(refined, row);
      ++refinedPerCategory[row.category];
    }
    const fs::path refinedPath = ctx.dir() / (scene + "_refined.csv");
    writeFileAtomic(refinedPath, refined);
    files.emplace_back("refined", refinedPath);
  }
  PredictionSummary summary;
  summary.scene = scene;
  summary.mode = mode_;
  if (mode_ == "agglomerated") summary.cellSize = cellSize_;
  summary.backend = backend_;
  summary.kernel = score_.kernel == ScoreKernel::Paper ? "paper" : "authors";
  summary.normaliser = score_.normaliser == ScoreNormaliser::Trained ? "trained" : "kept";
  summary.threshold = threshold_;
  summary.scoresFrom = writeAllScores_ ? 0.0 : std::min(threshold_, writeFrom_);
  summary.scenePoints = points.size();
  summary.testPoints = tests.size();
  summary.searchRadius = model.searchRadius;
  summary.pairs = model.pairs.size();
  summary.centroids = model.centroids;
  summary.keypoints = model.keypoints;
  summary.matches = counts.matches;
  summary.testPointsWithAMatch = counts.pointsWithMatch;
  summary.matchesPerCategory = perCategory;
  summary.matchesPerPair = perPair;
  summary.collisionTest = bool(model.collision);
  summary.rejectedByCollision = counts.collisions.rejected;
  summary.rejectedPerCategory = counts.collisions.perCategory;
  summary.refine = model.refines;
  summary.refineSeeds = counts.refined.seeds;
  summary.refinedMatches = counts.refined.matches.size();
  summary.refinedPerCategory = refinedPerCategory;
  summary.refineRejectedByCollision = counts.refined.rejected;
  writePredictionSummary(jsonPath, summary);
  files.insert(files.begin(), {{"predictions", csvPath}, {"points", plyPath}, {"summary", jsonPath}});
  return counts;
}

void PredictStage::predictScene(StageContext& ctx, const Model& model, const std::string& scene,
                                const std::string& pointsPath, const std::string& key) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const ScenePoints stored = readScenePoints(pointsPath);
  const std::vector<Vec3f>& points = stored.points.positions;
  if (points.empty()) throw Error(pointsPath + ": the scene has no points");
  const auto search = makeTestVectorSearch(searchBackendFromName(backend_), points);
  const std::size_t count =
      testPoints_ > 0 ? std::size_t(testPoints_)
                      : std::max<std::size_t>(1, std::size_t(std::llround(testFraction_ * double(points.size()))));
  if (testPoints_ > 0 && std::size_t(testPoints_) > points.size())
    warn(scene + ": test_points " + std::to_string(testPoints_) + " exceeds the scene's " +
         std::to_string(points.size()) + " points; using every point");
  const std::vector<std::uint32_t> tests = selectTestPoints(points.size(), count, deriveSeed(ctx.seed(), scene));
  const auto t1 = Clock::now();
  std::vector<float> scores;
  const std::vector<double> secondsPerModel = scoreScene(model, *search, points, tests, scores, scene);
  const auto t2 = Clock::now();
  // The rows that would be written (matches, and write_scores_from's) are tested; write_all_scores'
  // rows below those are written as scored.
  SceneCounts found;
  std::unique_ptr<PointBoxIndex> index;
  if (model.collision || model.refines) index = std::make_unique<PointBoxIndex>(points, 0.05);
  if (model.collision)
    found.collisions = model.collision->apply(*index, points, tests, model.slotOffset, model.slots,
                                              float(std::min(threshold_, writeFrom_)), float(threshold_), scores);
  const auto t3 = Clock::now();
  if (model.refines)
    found.refined = refineNearMisses({model.models, model.where, model.refined, model.slotOffset, model.slots, *search,
                                      points, *index, tests, scores, float(threshold_), model.collision.get()},
                                     refine_);
  const auto t4 = Clock::now();

  std::vector<std::pair<std::string, fs::path>> files;
  const SceneCounts counts = writeSceneOutputs(ctx, model, scene, points, tests, scores, std::move(found), files);
  const CollisionCounts& collisions = counts.collisions;
  const double scoring = std::chrono::duration<double>(t2 - t1).count();
  const double colliding = std::chrono::duration<double>(t3 - t2).count();
  const double refining = std::chrono::duration<double>(t4 - t3).count();
  nlohmann::json timing = {{"scene", scene},
                           {"threads", ctx.threads()},
                           {"load_and_index_seconds", std::chrono::duration<double>(t1 - t0).count()},
                           {"scoring_seconds", scoring},
                           {"collision_seconds", colliding},
                           {"collision_rows_tested", collisions.tested},
                           {"refine_seconds", refining},
                           {"refine_points_scored", counts.refined.scored},
                           {"ms_per_test_point", tests.empty() ? 0.0 : 1e3 * scoring / double(tests.size())},
                           {"test_points_per_second", scoring > 0 ? double(tests.size()) / scoring : 0.0}};
  if (mode_ == "single") {
    nlohmann::json perPairSeconds = nlohmann::json::object();
    for (std::size_t m = 0; m < model.pairs.size(); ++m) perPairSeconds[model.pairs[m].name] = secondsPerModel[m];
    timing["seconds_per_pair"] = perPairSeconds;
  }
  writeFileAtomic(ctx.dir() / "timings" / (scene + ".json"), timing.dump(2) + "\n");
  ctx.done(scene, key, files);
  if (counts.matches == 0)
    warn(scene + ": no (pair, orientation) scored at or above the threshold " +
         std::to_string(threshold_).substr(0, 4) + " at any of " + std::to_string(tests.size()) + " test points");
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "%s: %zu points, %zu test points, %zu matches at %zu of them, %.2f ms per test point; %zu matches "
                "rejected by the collision test (%.2f ms per test point)",
                scene.c_str(), points.size(), tests.size(), counts.matches, counts.pointsWithMatch,
                tests.empty() ? 0.0 : 1e3 * scoring / double(tests.size()), collisions.rejected,
                tests.empty() ? 0.0 : 1e3 * colliding / double(tests.size()));
  info(buffer);
  if (model.refines) {
    std::snprintf(buffer, sizeof buffer,
                  "%s: %zu near misses refined (%zu scene points scored, %.2f s): %zu refined matches, %zu "
                  "candidates rejected by the collision test",
                  scene.c_str(), counts.refined.seeds, counts.refined.scored, refining, counts.refined.matches.size(),
                  counts.refined.rejected);
    info(buffer);
  }
}

}  // namespace aff
