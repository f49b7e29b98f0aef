// The Interaction Tensor of one affordance-object pair (paper III-A): IBS points, their provenance
// vectors to the scene object, weights, the reference point and the keypoints sampled from them in
// every orientation. computeInteractionTensor() is the whole training step on posed meshes; the
// descriptor's binary form is what agglomeration and prediction load.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

struct TrainOptions {
  std::size_t querySamples = 100000;  // surface samples on the query object (authors: 100k)
  std::size_t sceneSamples = 300000;  // on the scene object near the query (authors: 300k)
  std::size_t keypoints = 512;        // N
  int orientations = 8;               // about +Z through the reference point
  bool weightedSampling = true;       // keypoints drawn with probability proportional to weight
  double radiusScale = 1.0;           // RAD = radiusScale * the query's bounding-box diagonal
  std::uint64_t seed = 0;
};

/// One keypoint in one orientation, relative to the reference point.
struct Keypoint {
  Vec3f position;    // IBS point - r, rotated
  Vec3f provenance;  // IBS point -> nearest scene sample, rotated
  float weight;      // 1 - |p| / |p|max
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
};

/// Trains on `query` (already posed in the scene object's frame) and `scene`. `reference`, when
/// given, replaces the default reference point (the scene sample closest to the query object).
/// Throws aff::Error for degenerate input (empty or flat meshes, objects too far apart).
InteractionTensor computeInteractionTensor(const Mesh& query, const Mesh& scene, const TrainOptions& options,
                                           const Vec3f* reference = nullptr);

/// The versioned binary descriptor: header, what prediction needs to turn a match into the query
/// object's pose (reference point, training pose, query size), then the keypoints.
struct Descriptor {
  static constexpr std::uint32_t kVersion = 2;
  std::string pair, category;
  std::string query;                       // the query object's name in the object library
  Mat4d trainingPose = Mat4d::Identity();  // query object frame -> scene object frame, as trained
  double queryDiagonal = 0;                // the query's bounding-box diagonal (sets the search region)
  Vec3f reference = Vec3f::Zero();
  int orientations = 0;
  std::uint32_t perOrientation = 0;
  std::vector<Keypoint> keypoints;  // orientations x perOrientation
};

Descriptor descriptorOf(const InteractionTensor& it, const std::string& pair, const std::string& category,
                        const std::string& query = "", const Mat4d& trainingPose = Mat4d::Identity());
void writeDescriptor(const std::filesystem::path& path, const Descriptor& d);
/// Throws aff::Error naming the file for a wrong magic, another version or a truncated file.
Descriptor readDescriptor(const std::filesystem::path& path);

}  // namespace aff
