#include "pipeline/io/obj.h"

#include <CGAL/IO/OBJ.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <fstream>

#include "pipeline/core/error.h"

namespace aff {

Mesh readObj(const std::filesystem::path& path) {
  using Point = CGAL::Simple_cartesian<double>::Point_3;
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": cannot open OBJ file");
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!CGAL::IO::read_OBJ(in, points, polygons, CGAL::parameters::verbose(false)))
    throw Error(path.string() + ": not a readable OBJ file");
  if (polygons.empty()) throw Error(path.string() + ": the OBJ file has no faces");
  Mesh mesh;
  mesh.positions.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point& p = points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw Error(path.string() + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
    mesh.positions.emplace_back(float(p.x()), float(p.y()), float(p.z()));
  }
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& poly = polygons[f];
    for (std::size_t idx : poly)
      if (idx >= points.size())
        throw Error(path.string() + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(idx) +
                    " but the file has " + std::to_string(points.size()) + " vertices");
    for (std::size_t k = 1; k + 1 < poly.size(); ++k)
      mesh.faces.push_back({std::uint32_t(poly[0]), std::uint32_t(poly[k]), std::uint32_t(poly[k + 1])});
  }
  return mesh;
}

}  // namespace aff
