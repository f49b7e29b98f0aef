#include "pipeline/io/obj.h"

#include <CGAL/IO/OBJ.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "pipeline/core/error.h"

namespace aff {

namespace {

// The OBJ text without the face lines of other materials. Vertex lines all stay, so indices
// (absolute or relative) keep their meaning; CGAL's reader parses the rest.
std::string selectMaterials(std::istream& in, const std::filesystem::path& path,
                            const std::vector<std::string>& materials) {
  std::string out, line, current;
  std::set<std::string> seen;
  std::size_t kept = 0;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "usemtl") {
      words >> current;
      seen.insert(current);
    } else if (keyword == "f") {
      if (std::find(materials.begin(), materials.end(), current) == materials.end()) continue;
      ++kept;
    }
    out += line;
    out += '\n';
  }
  if (kept == 0) {
    std::string names;
    for (const auto& m : seen) names += (names.empty() ? "" : ", ") + m;
    std::string wanted;
    for (const auto& m : materials) wanted += (wanted.empty() ? "" : ", ") + m;
    throw Error(path.string() + ": no faces with material " + wanted +
                " (the file's materials: " + (names.empty() ? "none" : names) + ")");
  }
  return out;
}

}  // namespace

Mesh readObj(const std::filesystem::path& path, const std::vector<std::string>& materials) {
  using Point = CGAL::Simple_cartesian<double>::Point_3;
  std::ifstream file(path);
  if (!file) throw Error(path.string() + ": cannot open OBJ file");
  std::istringstream selected;
  if (!materials.empty()) selected.str(selectMaterials(file, path, materials));
  std::istream& in = materials.empty() ? static_cast<std::istream&>(file) : selected;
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
  if (!materials.empty()) {
    // Keep only the vertices the selected faces use, in the order the faces first use them.
    std::vector<std::uint32_t> remap(mesh.positions.size(), std::uint32_t(-1));
    std::vector<Vec3f> used;
    for (auto& f : mesh.faces)
      for (auto& v : f) {
        if (remap[v] == std::uint32_t(-1)) remap[v] = std::uint32_t(used.size()), used.push_back(mesh.positions[v]);
        v = remap[v];
      }
    mesh.positions = std::move(used);
  }
  return mesh;
}

}  // namespace aff
