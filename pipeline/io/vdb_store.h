// The scene store: a scene's points (positions and colours) as an OpenVDB points grid
// (`points::PointDataGrid`, one file per scene). Files are byte-identical for identical input: the
// random UUID OpenVDB puts in every file header is replaced by one derived from the file's content.
#pragma once

#include <filesystem>
#include <string>

#include "pipeline/core/types.h"

namespace aff {

/// Initialises OpenVDB's type registry; safe to call more than once and from any thread.
void initializeVdb();

struct ScenePoints {
  PointCloud points;       // colours always present after reading (white when none were stored)
  double voxelSize = 0.0;  // the grid's voxel size in metres
};

/// Writes `points` as a PointDataGrid named "points" with attributes P and Cd (Vec3f, 0..1) and the
/// voxel size as the grid transform. Atomic. Throws aff::Error on failure.
void writeScenePoints(const std::filesystem::path& path, const PointCloud& points, double voxelSize);

/// Reads a file written by writeScenePoints. Points come back leaf by leaf (OpenVDB's order), which is
/// deterministic for a given file. Throws aff::Error naming the file if it is not such a file.
ScenePoints readScenePoints(const std::filesystem::path& path);

}  // namespace aff
