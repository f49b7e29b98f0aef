// The descriptors that cross stage boundaries, as plain types: a pair's trained descriptor (what
// train.interaction writes and the single baseline scores) and the agglomerated descriptor of many
// pairs (what agglomerate.descriptors writes and prediction scores). Their files are read and written
// by pipeline/io/descriptor_io.h; the algorithms that make them live in their stages.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

/// One keypoint in one orientation, relative to the reference point.
struct Keypoint {
  Vec3f position;    // IBS point - r, rotated
  Vec3f provenance;  // IBS point -> nearest scene sample, rotated
  float weight;      // 1 - |p| / |p|max, in [0, 1]
};

/// One pair's descriptor: what prediction needs to turn a match into the query object's pose
/// (reference point, training pose, query size), then the keypoints, orientation-major.
struct Descriptor {
  std::string pair, category;
  std::string query;                       // the query object's name in the object library
  Mat4d trainingPose = Mat4d::Identity();  // query object frame -> scene object frame, as trained
  double queryDiagonal = 0;                // the query's bounding-box diagonal (sets the search region)
  Vec3f reference = Vec3f::Zero();         // r, in the scene object frame
  int orientations = 0;
  std::uint32_t perOrientation = 0;
  std::vector<Keypoint> keypoints;  // orientations x perOrientation
};

/// A keypoint kept in an agglomeration cell, with where it came from.
struct KeptKeypoint {
  std::uint32_t pair;         // index into the agglomerated descriptor's pairs
  std::uint16_t orientation;  // 0 .. orientations-1
  Vec3f position;             // relative to the reference point, as in the descriptor
  Vec3f provenance;
  float weight;
};

/// One non-empty cell of the agglomeration grid.
struct Centroid {
  Vec3f position;                      // mean of the kept keypoints
  std::uint32_t first = 0, count = 0;  // range in Agglomerated::kept
};

/// The result of Algorithm 1 on a grid of one cell size.
struct Agglomerated {
  double cellSize = 0;
  Vec3f origin = Vec3f::Zero();     // corner of the grid: the minimum of all keypoints
  std::vector<Centroid> centroids;  // sorted by cell (x, then y, then z)
  std::vector<KeptKeypoint> kept;
  std::size_t keypointsBefore = 0;
};

/// What prediction needs of each agglomerated pair besides its keypoints.
struct AgglomeratedPair {
  std::string name, category, query;
  int orientations = 0;
  Vec3f reference = Vec3f::Zero();         // r, in the training scene object's frame
  Mat4d trainingPose = Mat4d::Identity();  // query object frame -> training scene object frame
  double queryDiagonal = 0;
  std::vector<double> normalisers;  // per orientation: the sum of the kept keypoints' weights
  // The weights of the pair's trained keypoints in one orientation (every orientation is the same
  // keypoints turned about +Z): what normalising by the whole descriptor (the paper's N^k, before
  // agglomeration dropped any) sums.
  std::vector<float> weights;
};

/// The agglomerated descriptor as later stages load it: the grid result plus, per pair, its name,
/// category, pose data and per-orientation normalisers.
struct AgglomeratedDescriptor {
  std::string key;  // "affordance" or "affordance_orientation"
  std::vector<AgglomeratedPair> pairs;
  Agglomerated grid;
};

/// The pair record of one descriptor, with its normalisers over all of its keypoints and the weights
/// of its first orientation.
AgglomeratedPair pairInfoOf(const Descriptor& d);

}  // namespace aff
