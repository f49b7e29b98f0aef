#include "stages/train/ibs.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <array>

#include "pipeline/core/error.h"

namespace aff {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<unsigned char, Kernel>;  // 0 query, 1 scene
using Tds = CGAL::Triangulation_data_structure_3<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;
}  // namespace

std::vector<Vec3f> interactionBisectorSurface(const std::vector<Vec3f>& query, const std::vector<Vec3f>& scene,
                                              const IbsOptions& options) {
  if (query.empty() || scene.empty())
    throw Error("the IBS needs samples of both objects (query " + std::to_string(query.size()) + ", scene " +
                std::to_string(scene.size()) + ")");
  std::vector<std::pair<Kernel::Point_3, unsigned char>> points;
  points.reserve(query.size() + scene.size());
  for (const auto& p : query) points.emplace_back(Kernel::Point_3(p.x(), p.y(), p.z()), 0);
  for (const auto& p : scene) points.emplace_back(Kernel::Point_3(p.x(), p.y(), p.z()), 1);
  // Range insertion sorts spatially first (fast), and the triangulation of a point set does not
  // depend on the insertion order except for degenerate (cospherical) configurations.
  const Delaunay dt(points.begin(), points.end());
  const double r2 = options.radius * options.radius;
  const double also2 = options.alsoRadius * options.alsoRadius;
  std::vector<Vec3f> ibs;
  for (auto cell = dt.finite_cells_begin(); cell != dt.finite_cells_end(); ++cell) {
    int scenes = 0;
    for (int k = 0; k < 4; ++k) scenes += cell->vertex(k)->info();
    if (scenes == 0 || scenes == 4) continue;  // all four from one object: not on the IBS
    const Kernel::Point_3 c = CGAL::circumcenter(cell->vertex(0)->point(), cell->vertex(1)->point(),
                                                 cell->vertex(2)->point(), cell->vertex(3)->point());
    const Vec3d p(c.x(), c.y(), c.z());
    const bool kept = (p - options.center).squaredNorm() <= r2 ||
                      (options.alsoRadius > 0 && (p - options.alsoCenter).squaredNorm() <= also2);
    if (kept && p.allFinite()) ibs.push_back(p.cast<float>());
  }
  if (ibs.empty())
    throw Error("no IBS point lies within " + std::to_string(options.radius) +
                " m of the query object (are the objects far apart?)");
  std::sort(ibs.begin(), ibs.end(), [](const Vec3f& a, const Vec3f& b) {
    return std::array<float, 3>{a.x(), a.y(), a.z()} < std::array<float, 3>{b.x(), b.y(), b.z()};
  });
  ibs.erase(std::unique(ibs.begin(), ibs.end()), ibs.end());
  return ibs;
}

}  // namespace aff
