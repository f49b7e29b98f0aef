// The Interaction Bisector Surface (paper III-A): the part of the Voronoi diagram of the union of the
// query and scene samples that separates the two objects. Every finite Delaunay cell (CGAL
// Delaunay_triangulation_3) whose four vertices come from both objects has a circumcentre, a Voronoi
// vertex equidistant from both objects; those within `radius` of `center` (or within the optional
// second sphere) are kept.
#pragma once

#include <vector>

#include "pipeline/core/types.h"

namespace aff {

struct IbsOptions {
  Vec3d center = Vec3d::Zero();  // the query object's centroid
  double radius = 1.0;           // RAD: the query's bounding-box diagonal (authors' code)
  // A second sphere whose IBS points are kept too (a pair's focus corridor); radius 0: none.
  Vec3d alsoCenter = Vec3d::Zero();
  double alsoRadius = 0;
};

/// IBS points for query samples `query` and scene samples `scene`, in a deterministic order (sorted
/// by position). Throws aff::Error when an input is empty or no point survives the clip.
std::vector<Vec3f> interactionBisectorSurface(const std::vector<Vec3f>& query, const std::vector<Vec3f>& scene,
                                              const IbsOptions& options);

}  // namespace aff
