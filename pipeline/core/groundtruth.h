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
    std::string model;                               // furniture: the catalogue's id of its CAD model
    Mat4d pose = Mat4d::Identity();                  // object frame -> scene frame
    Vec3d min = Vec3d::Zero(), max = Vec3d::Zero();  // its bounding box in the scene
  };
  /// A place of a piece of furniture and the category it affords: a horizontal top (a seat, a
  /// table top, a shelf board, a saddle), a bar things hang from or a sink's basin.
  struct Surface {
    std::string object;
    std::string affordance;
    double height = 0;                                                             // z of the top
    Eigen::Vector2d min = Eigen::Vector2d::Zero(), max = Eigen::Vector2d::Zero();  // its x-y extent
    std::string shape = "surface";                   // surface, bar (height: its axis's) or basin (height: its floor's)
    std::string model;                               // furniture: the catalogue's id of the CAD model it is on
    Vec3d from = Vec3d::Zero(), to = Vec3d::Zero();  // bar: its axis
    Vec3d outlet = Vec3d::Zero();                    // basin: the tap's outlet above it
  };

  std::string scene;
  std::string sceneType;  // kitchen, office, living_room, bedroom, ...
  std::string frame = "aligned (after axisAlignment)";
  double width = 0, depth = 0, height = 0;  // the room's size
  std::string furniture = "boxes";          // boxes (the project's own), or unseen (catalogue models no pair saw)
  double surfaceNoise = 0;                  // metres: the noise added to the scanned mesh (synthesize's surface_noise)
  std::vector<Box> objects;
  std::vector<PlacedObject> libraryObjects;
  std::vector<Surface> surfaces;
};

}  // namespace aff
