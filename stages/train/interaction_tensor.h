// The Interaction Tensor of one affordance-object pair (paper III-A): IBS points, their provenance
// vectors to the scene object, weights, the reference point and the keypoints sampled from them in
// every orientation. computeInteractionTensor() is the whole training step on posed meshes;
// descriptorOf() turns it into the Descriptor that agglomeration and prediction load.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/core/descriptor.h"
#include "pipeline/core/pair_pose.h"
#include "pipeline/core/types.h"
#include "pipeline/engine/options.h"

namespace aff {

/// How a pair is trained. The initialisers are the defaults of train.interaction's options.
struct TrainOptions {
  std::size_t querySamples = 100000;  // surface samples on the query object (authors: 100k)
  std::size_t sceneSamples = 300000;  // on the scene object near the query (authors: 300k)
  std::size_t keypoints = 512;        // N
  int orientations = 8;               // about +Z through the reference point
  bool weightedSampling = true;       // keypoints drawn with probability proportional to weight
  double radiusScale = 1.0;           // RAD = radiusScale * the query's bounding-box diagonal
  bool focus = true;                  // honour the pairs' focus regions (false: the paper's training)
  bool floor = true;                  // honour the pairs' floor (false: the scene object alone, as the paper)
  std::uint64_t seed = 0;             // not an option: the stage derives it from the run seed and the pair

  /// Binds every field but the seed to `table` as an option (name, help, allowed values), with the
  /// field's current value as its default.
  void declare(OptionTable& table);
  /// Throws aff::Error "train options: keypoints: 0 is out of range (allowed: an integer >= 1 and
  /// <= 100000)" for the first field outside what declare() allows.
  void check() const;
};

struct InteractionTensor {
  std::vector<Vec3f> ibs;           // every IBS point within RAD (scene object frame)
  std::vector<Vec3f> provenance;    // one per IBS point
  std::vector<float> weights;       // one per IBS point, in [0, 1]
  Vec3f reference = Vec3f::Zero();  // r, in the scene object frame
  double radius = 0;                // RAD
  Vec3f queryCentroid = Vec3f::Zero();
  double queryDiagonal = 0;
  float minProvenance = 0, maxProvenance = 0;
  std::vector<std::uint32_t> selected;  // the IBS points chosen as keypoints
  int orientations = 0;
  std::vector<Keypoint> keypoints;  // orientations x selected.size(), orientation-major
  // With a focus: the radius of the clip sphere around its centre (reaching the query), how many
  // IBS points have provenance vectors ending in it and how many of them were chosen as keypoints.
  double focusClip = 0;
  std::size_t focusPoints = 0, focusKeypoints = 0;
  std::size_t streamSamples = 0;  // Fill: samples of the water stream added to the query's
  // Hang on top of a bar: the probe's samples (from probeStart on the query's side), the IBS points
  // nearest them and the keypoints drawn from those.
  std::size_t probeStart = 0, probeSamples = 0, probePoints = 0, probeKeypoints = 0;
  std::size_t floorSamples = 0;    // a floor pair: samples of the floor added to the scene's
  std::size_t floorKeypoints = 0;  // and the keypoints whose provenance vectors end on the floor
};

/// Trains on `query` (already posed in the scene object's frame) and `scene`. `reference`, when
/// given, replaces the default reference point (the scene sample closest to the query object).
/// `focus`, when given (and options.focus), adds to the IBS the corridor between the query and the
/// focus sphere (a sphere around its centre reaching the query; the scene object there sampled at
/// the same density) and draws round(share * keypoints) of the keypoints from the IBS points whose
/// provenance vectors end in the sphere, the rest from the others, each by the same sampling rule.
/// A focus with a stream (Fill) adds samples of a vertical tube from the stream's top down to the
/// query's top to the query's side of the IBS (none where the query reaches higher). A focus with a
/// probe (free space the affordance needs: under the bar for an object resting on top of it, in
/// front of a Fill pair's outlet) adds samples of a vertical tube there to the query's side and
/// draws round(probe share * keypoints) of the keypoints from the IBS points nearest them (before
/// the focus's share, from the others).
/// `floor` (and options.floor) adds to the scene's side the floor the scene object stands on (a
/// horizontal square at its lowest point under the query's footprint, sampled as densely as the
/// scene object): for a query that rests on it too (Sit: the feet), whose lowest point must lie
/// within 5 cm above it. The reference point stays on the scene object.
/// Throws aff::Error for degenerate input (empty or flat meshes, objects too far apart, a focus
/// that holds no part of the scene object or too few IBS points).
InteractionTensor computeInteractionTensor(const Mesh& query, const Mesh& scene, const TrainOptions& options,
                                           const Vec3f* reference = nullptr, const PairFocus* focus = nullptr,
                                           bool floor = false);

/// The descriptor of a trained pair (pipeline/core/descriptor.h; its file: pipeline/io/descriptor_io.h).
Descriptor descriptorOf(const InteractionTensor& it, const std::string& pair, const std::string& category,
                        const std::string& query = "", const Mat4d& trainingPose = Mat4d::Identity());

}  // namespace aff
