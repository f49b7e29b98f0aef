// Agglomeration of many descriptors (paper Algorithm 1): all keypoints of all pairs and orientations,
// relative to their reference points, binned on a uniform grid of cell size e. In every non-empty
// cell, per key (the affordance, as the authors' code does, or the affordance and orientation), the
// keypoint closest to the cell centre is kept; the cell's centroid is the mean of its kept keypoints.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "stages/train/interaction_tensor.h"

namespace aff {

enum class AgglomerationKey { Affordance, AffordanceOrientation };

/// A keypoint kept in a cell, with where it came from.
struct KeptKeypoint {
  std::uint32_t pair;         // index into the input descriptors
  std::uint16_t orientation;  // 0 .. orientations-1
  Vec3f position;             // relative to the reference point, as in the descriptor
  Vec3f provenance;
  float weight;
};

struct Centroid {
  Vec3f position;                      // mean of the kept keypoints
  std::uint32_t first = 0, count = 0;  // range in Agglomerated::kept
};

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
};

/// The agglomerated descriptor as later stages load it: the grid result plus, per pair, its name,
/// category, pose data and per-orientation normalisers.
struct AgglomeratedDescriptor {
  static constexpr std::uint32_t kVersion = 2;
  std::string key;  // "affordance" or "affordance_orientation"
  std::vector<AgglomeratedPair> pairs;
  Agglomerated grid;
};

/// The pair record of one descriptor, with its normalisers over all of its keypoints.
AgglomeratedPair pairInfoOf(const Descriptor& d);

AgglomeratedDescriptor makeAgglomeratedDescriptor(const std::vector<Descriptor>& descriptors, Agglomerated grid,
                                                  AgglomerationKey key);
void writeAgglomerated(const std::filesystem::path& path, const AgglomeratedDescriptor& d);
/// Throws aff::Error naming the file for a wrong magic, another version or inconsistent contents.
AgglomeratedDescriptor readAgglomerated(const std::filesystem::path& path);

/// Algorithm 1 over `descriptors` with cell size `cell` (> 0). Ties in the distance to the cell centre
/// go to the lower (pair, orientation, index), so the result does not depend on input order within
/// a pair. Throws aff::Error for a non-positive cell size or descriptors without keypoints.
Agglomerated agglomerate(const std::vector<Descriptor>& descriptors, double cell, AgglomerationKey key);

}  // namespace aff
