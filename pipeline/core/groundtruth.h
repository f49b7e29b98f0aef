// A scene's ground truth: the furniture, the library objects placed in it and the surfaces that
// afford something, in the aligned scene frame (after axisAlignment; metres, +Z up). synthesize.scenes
// writes it as `<scene>_groundtruth.json`; any ScanNet folder may carry one of the same form, and
// readers.scannet passes it on beside the scene's points. pipeline/io/groundtruth_json.h reads and
// writes the file.
#pragma once

#include <string>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

struct SceneGroundTruth {
  /// A piece of furniture (or a part of one: a table's top and legs are separate boxes).
  struct Box {
    std::string name;
    Vec3d min = Vec3d::Zero(), max = Vec3d::Zero();
  };
  /// A library object placed in the room, on the floor or on a surface.
  struct PlacedObject {
    std::string object;                              // its name in the object library
    std::string on;                                  // the furniture it stands on, or "floor"
    std::string affordance;                          // the category it affords (Fill, Hang, Sit), or empty for props
    Mat4d pose = Mat4d::Identity();                  // object frame -> scene frame
    Vec3d min = Vec3d::Zero(), max = Vec3d::Zero();  // its bounding box in the scene
  };
  /// The horizontal top of a piece of furniture and the category it affords.
  struct Surface {
    std::string object;
    std::string affordance;
    double height = 0;                                                             // z of the top
    Eigen::Vector2d min = Eigen::Vector2d::Zero(), max = Eigen::Vector2d::Zero();  // its x-y extent
  };

  std::string scene;
  std::string sceneType;  // kitchen, office, living_room, bedroom, ...
  std::string frame = "aligned (after axisAlignment)";
  double width = 0, depth = 0, height = 0;  // the room's size
  std::vector<Box> objects;
  std::vector<PlacedObject> libraryObjects;
  std::vector<Surface> surfaces;
};

}  // namespace aff
