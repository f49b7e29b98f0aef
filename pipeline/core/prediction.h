// One prediction of predict.affordances: at a test point of a scene, a (pair, orientation) whose
// score reached the threshold (or any score, with write_all_scores), and the query object's pose
// there. The rows of `<scene>.csv`; pipeline/io/predictions_csv.h reads and writes them.
#pragma once

#include <cstdint>
#include <string>

#include "pipeline/core/types.h"

namespace aff {

struct Prediction {
  std::string scene;
  std::uint64_t testPoint = 0;     // the test point's number in the scene's draw (0, 1, ...)
  std::uint32_t pointIndex = 0;    // the test point's index in the scene's stored points
  Vec3d position = Vec3d::Zero();  // the test point t (aligned scene frame, metres)
  std::string pair, category;
  int orientation = 0;             // 0 .. orientations-1
  double angle = 0;                // degrees about +Z: 360 orientation / orientations
  double score = 0;                // in [0, 1]
  Mat4d pose = Mat4d::Identity();  // query object frame -> scene frame
};

}  // namespace aff
