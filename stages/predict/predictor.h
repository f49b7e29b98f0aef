// One-shot multiple-affordance scoring (paper III-C). A descriptor (the agglomerated one, or a single
// pair's own keypoints for the baseline) is compiled once into flat arrays; then, for a test point
// t, every centroid c gets its test vector v = n - (t + c) from the nearest scene point n in the
// search region, every keypoint k kept at c compares v with its provenance vector p_k, and every
// (pair, orientation) slot sums its keypoints' kernel values:
//   D_k = |v - p_k| / |p_k|,  s = sum_k a_k exp(-b_k D_k^2) / sum_k a_k,
// the sum in the divisor over the slot's kept keypoints or, with ScoreNormaliser::Trained, over all
// of the pair's trained keypoints.
// The authors' kernel: a_k = w_k, b_k = 1 / (2 sigma_k^2), sigma_k = 0.4 (1 + w_k).
// The paper's printed Eq. 3, s = 1/N sum_k 1/sqrt(2 pi w_k^2) exp(-D_k^2 / (2 w_k^2)): sigma_k =
// max(w_k, min_sigma) and a_k = 1 / (sqrt(2 pi) sigma_k), each term the Gaussian density of width
// sigma_k (narrow windows, the small weights, count the most), the score that sum over its largest
// possible value, so in [0, 1]. (Until December 2026 a_k was w_k / (sqrt(2 pi) sigma_k): a plain mean.)
//
// Exactness: the nearest scene point is found by comparing squared distances in float, evaluated as
// dx*dx + dy*dy + dz*dz (squaredDistance in types.h); points closer than float resolution tie, and a
// tie goes to the lowest index. Every backend and the brute-force reference keep this rule, so
// "exact" means the same index as a float brute force.
//
// With a threshold, slots are abandoned as soon as they cannot reach it: every term is at most a_k,
// so once a slot's deficit sum_k (a_k - term_k) over the keypoints seen exceeds its normaliser less
// threshold times its divisor, no remaining keypoint can lift it back, and a centroid whose slots are all
// abandoned is not searched at all. A slot still alive has seen all its keypoints so far, so its
// deficit is the static sum of a_k through its last keypoint scored less its running sum: the
// sums are all that is accumulated. The centroids are ordered so that this happens early: the 5 %
// carrying the largest share of their slots' mass first, then the next 10 %, then the rest, each
// tier in Morton order for the searches' warm starts; the centroids beyond 0.8 of the search
// radius come last, as their searches cost the most. Scores that reach the threshold are the same
// bits as without it: the surviving slots see every one of their terms, in the same order.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "pipeline/core/descriptor.h"
#include "pipeline/core/types.h"
#include "pipeline/engine/options.h"
#include "stages/predict/test_vectors.h"

namespace aff {

enum class ScoreKernel { Authors, Paper };
/// What a slot's kernel sum is divided by: the coefficients of the keypoints it kept (this
/// project's default, scores in [0, 1] whatever agglomeration dropped), or of all the pair's trained
/// keypoints (the paper's N^k: a slot that lost keypoints to agglomeration scores lower, as the
/// single baseline would see it). The same for the single baseline, which keeps every keypoint.
enum class ScoreNormaliser { Kept, Trained };

/// How test points are scored. The initialisers are the defaults of predict.affordances' options.
struct ScoreOptions {
  ScoreKernel kernel = ScoreKernel::Authors;
  ScoreNormaliser normaliser = ScoreNormaliser::Kept;
  double paperMinSigma = 0.05;  // the paper kernel's clamp on sigma = w (undefined at w = 0)
  double radiusScale = 0.5;     // search region radius = radiusScale * the largest query diagonal
  // Not an option: the single baseline searches a pair's keypoints in Morton order of cells of this
  // size, metres (the agglomerated descriptor uses its own cell size). It sets the order of the
  // searches' warm starts, so it changes speed only, and scores in the last bits of their sums.
  double singleOrderCell = 0.01;

  /// Binds kernel, normaliser, paper_min_sigma and search_radius_scale to `table`, with the fields' current
  /// values as defaults.
  void declare(OptionTable& table);
  /// Throws aff::Error "score options: <option>: <problem> (allowed: ...)" for a field outside what
  /// declare() allows.
  void check() const;
};

/// What scoring needs of one kept keypoint, side by side: the scoring skips most centroids, so a
/// centroid's keypoints should be one or two cache lines, not a line in each of five arrays.
struct ScoringKeypoint {
  Vec3f provenance;
  float rate = 0;         // b_k / |p_k|^2: the term is a_k exp(-rate_k |v - p_k|^2)
  float coefficient = 0;  // a_k
  std::uint32_t slot = 0;
  double through = 0;  // sum of a_j over the keypoints j <= k of the same slot
};

/// A descriptor compiled for scoring. Slots number the (pair, orientation) combinations.
struct PredictorModel {
  std::vector<AgglomeratedPair> pairs;
  std::vector<std::uint32_t> slotOffset;  // per pair: its first slot; slot = offset + orientation
  std::uint32_t slots = 0;
  std::vector<Vec3f> centroids;       // relative to the reference point
  std::vector<std::uint32_t> begin;   // centroids.size() + 1: each centroid's keypoint range
  std::vector<ScoringKeypoint> kept;  // in centroid order
  std::vector<std::uint32_t> slot;    // kept[k].slot again, packed for the scan for live centroids
  std::vector<double> normaliser;     // per slot: sum of a_k (0: the slot can never score)
  std::vector<double> divisor;        // per slot: what its sum is divided by (ScoreNormaliser), >= normaliser
  float searchRadius = 0;
  std::size_t keypoints() const { return kept.size(); }
};

/// Compiles the agglomerated descriptor. Throws aff::Error if it has no centroids.
PredictorModel compileAgglomerated(const AgglomeratedDescriptor& d, const ScoreOptions& options);
/// Compiles one pair's own keypoints (the `single` baseline: each keypoint is its own centroid).
/// `searchRadius` > 0 replaces the one derived from the pair's own query diagonal.
PredictorModel compileSingle(const Descriptor& d, const ScoreOptions& options, float searchRadius = 0);

/// How far a pair's keypoints expect the scene: the share of its keypoint mass (coefficients a_k)
/// whose expected nearest point, centroid plus provenance, lies beyond the search radius (the
/// search then answers with a nearer point, and the keypoint cannot match where the pair is
/// afforded), and the farthest such point from the test point.
struct SearchReach {
  std::string pair;
  double beyond = 0;  // in [0, 1]
  float reach = 0;    // metres
};
/// One entry per pair of `model`, in its order.
std::vector<SearchReach> searchReachOf(const PredictorModel& model);

/// Reusable per-thread buffers for scoreTestPoint.
struct ScoreScratch {
  std::vector<std::uint32_t> active;                          // one batch's centroids still worth searching
  std::vector<Vec3f> offsets;                                 // and their positions
  std::vector<std::uint32_t> kept;                            // one batch's keypoints of live slots
  std::vector<double> sums, seen, allowed;                    // per slot
  std::vector<std::uint8_t> dead;                             // per slot: known to be abandoned
  std::vector<float, Eigen::aligned_allocator<float>> terms;  // one batch's kernel values
};

/// The score of every slot at test point t (scene point `self`), written to scores[0 .. slots).
/// threshold > 0: slots that provably score below it are abandoned and get -1; the others get their
/// exact scores. threshold = 0: every slot's score.
/// `slotThresholds` (model.slots entries), if given, replaces `threshold` slot by slot: 0 scores the
/// slot in full, above 1 leaves it unscored (-1) and unsearched. A slot's score, where it reaches its
/// threshold, has the same bits whatever the other slots' thresholds are.
void scoreTestPoint(const PredictorModel& model, const TestVectorSearch& search, const Vec3f& t, std::uint32_t self,
                    ScoreScratch& scratch, float* scores, float threshold = 0, const float* slotThresholds = nullptr);

/// The query object's pose for a match of `pair` in orientation `o` at test point t:
/// Translate(t) * RotZ(2 pi o / orientations) * Translate(-r) * T_train.
Mat4d predictedPose(const AgglomeratedPair& pair, int orientation, const Vec3f& t);

/// `count` distinct indices in [0, n), drawn uniformly with the seed (partial Fisher-Yates on raw
/// mt19937_64 output, so every platform draws the same), returned in ascending order.
std::vector<std::uint32_t> selectTestPoints(std::size_t n, std::size_t count, std::uint64_t seed);

/// The order to score test points in: positions in `tests` sorted by the Morton code of their
/// points (ties by position in `tests`). Test points scored one after another on a thread are then
/// neighbours, and find the scene's index around them still in cache. Scores do not depend on it.
std::vector<std::uint32_t> spatialOrder(const std::vector<Vec3f>& points, const std::vector<std::uint32_t>& tests);

}  // namespace aff
