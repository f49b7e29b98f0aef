#include "pipeline/core/furniture.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "pipeline/core/error.h"

namespace aff {

const std::vector<std::string>& furnitureKinds() {
  static const std::vector<std::string> kinds = {"chair", "armchair", "stool", "bench", "sofa", "bed",    "table",
                                                 "desk",  "counter",  "shelf", "rack",  "sink", "vehicle"};
  return kinds;
}

SurfaceSearch defaultSurfaceSearch(const std::string& kind) {
  SurfaceSearch s;
  // Seat heights: dining chairs and armchairs 0.35-0.5 m, bar stools up to 0.8, benches and sofas
  // 0.35-0.5, beds 0.3-0.7 (the mattress's top); a vehicle's saddle 0.5-0.95.
  if (kind == "chair" || kind == "armchair")
    s = {"Sit", 0.3, 0.7, 0.04, 0.2, 0.3, false};
  else if (kind == "stool")
    s = {"Sit", 0.35, 0.9, 0.03, 0.18, 0.3, false};
  else if (kind == "bench" || kind == "sofa")
    s = {"Sit", 0.3, 0.6, 0.05, 0.2, 0.3, true};
  else if (kind == "bed")
    s = {"Sit", 0.25, 0.8, 0.3, 0.5, 0.3, false};
  else if (kind == "table" || kind == "desk" || kind == "counter")
    s = {"Place", 0.25, 1.2, 0.05, 0.2, 0.15, true};
  else if (kind == "shelf")
    s = {"Place", 0.02, 2.5, 0.03, 0.15, 0.1, true};
  else if (kind == "vehicle")
    s = {"Ride", 0.45, 1.0, 0.01, 0.08, 0.3, false};
  else if (kind == "rack" || kind == "sink")
    s.category.clear();
  else
    throw Error("unknown furniture kind '" + kind + "'");
  return s;
}

namespace {

struct Face {
  Vec3d a, b, c;
  double area, z;
};

// The grid cells (of `cell`, keyed by integer x, y) whose centres the face's footprint covers;
// the cell of its centroid stands in for a face smaller than a cell.
void rasterize(const Face& f, double cell, std::map<std::pair<long, long>, double>& out) {
  const double x0 = std::min({f.a.x(), f.b.x(), f.c.x()}), x1 = std::max({f.a.x(), f.b.x(), f.c.x()});
  const double y0 = std::min({f.a.y(), f.b.y(), f.c.y()}), y1 = std::max({f.a.y(), f.b.y(), f.c.y()});
  auto edge = [](const Vec3d& p, const Vec3d& q, double x, double y) {
    return (q.x() - p.x()) * (y - p.y()) - (q.y() - p.y()) * (x - p.x());
  };
  bool any = false;
  for (long i = long(std::ceil(x0 / cell - 0.5)); (double(i) + 0.5) * cell <= x1; ++i)
    for (long j = long(std::ceil(y0 / cell - 0.5)); (double(j) + 0.5) * cell <= y1; ++j) {
      const double x = (double(i) + 0.5) * cell, y = (double(j) + 0.5) * cell;
      const double e0 = edge(f.a, f.b, x, y), e1 = edge(f.b, f.c, x, y), e2 = edge(f.c, f.a, x, y);
      if ((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0)) {
        out[{i, j}] += 0;
        any = true;
      }
    }
  if (!any) {
    const Vec3d m = (f.a + f.b + f.c) / 3;
    out[{long(std::floor(m.x() / cell)), long(std::floor(m.y() / cell))}] += 0;
  }
}

}  // namespace

std::vector<AffordedRegion> findHorizontalSurfaces(const Mesh& mesh, const SurfaceSearch& search) {
  if (search.category.empty()) return {};
  if (!(search.cell > 0)) throw Error("findHorizontalSurfaces: cell must be > 0");
  using Cell = std::pair<long, long>;
  const double cell = search.cell;
  std::vector<Face> up;
  std::map<Cell, std::vector<double>> below;  // per cell, the heights of the downward faces over it
  for (const auto& t : mesh.faces) {
    Face f{mesh.positions[t[0]].cast<double>(), mesh.positions[t[1]].cast<double>(),
           mesh.positions[t[2]].cast<double>(), 0, 0};
    const Vec3d n = (f.b - f.a).cross(f.c - f.a);
    const double len = n.norm();
    if (!(len > 0)) continue;
    f.area = 0.5 * len;
    f.z = (f.a.z() + f.b.z() + f.c.z()) / 3;
    if (n.z() > 0.9 * len && f.z >= search.zLo && f.z <= search.zHi) up.push_back(f);
    if (n.z() < -0.5 * len) {
      std::map<Cell, double> cells;
      rasterize(f, cell, cells);
      for (const auto& c : cells) below[c.first].push_back(f.z);
    }
  }
  for (auto& [c, z] : below) std::sort(z.begin(), z.end());
  // Layers: runs of centimetre bins that hold upward faces.
  std::map<long, std::vector<std::size_t>> bins;
  for (std::size_t i = 0; i < up.size(); ++i) bins[long(std::floor(up[i].z / 0.01))].push_back(i);
  std::vector<std::vector<std::size_t>> layers;
  long previous = 0;
  for (const auto& [bin, faces] : bins) {
    if (layers.empty() || bin != previous + 1) layers.emplace_back();
    layers.back().insert(layers.back().end(), faces.begin(), faces.end());
    previous = bin;
  }
  struct Found {
    AffordedRegion region;
    double area;
  };
  std::vector<Found> found;
  for (const auto& layer : layers) {
    // The layer's cells, each with the highest upward face over it and its faces' area and moment.
    struct Top {
      double z = -std::numeric_limits<double>::infinity(), area = 0, moment = 0;
    };
    std::map<Cell, Top> cells;
    for (const std::size_t k : layer) {
      std::map<Cell, double> covered;
      rasterize(up[k], cell, covered);
      const double share = up[k].area / double(covered.size());
      for (const auto& c : covered) {
        Top& t = cells[c.first];
        t.z = std::max(t.z, up[k].z);
        t.area += share;
        t.moment += share * up[k].z;
      }
    }
    // Free space above: a cell under a downward face nearer than minClearance (a chair's back
    // leaning over the seat's rear, the next board of a shelf) is no place.
    std::map<Cell, double> clearance;
    for (const auto& [c, t] : cells) {
      double free = std::numeric_limits<double>::infinity();
      const auto over = below.find(c);
      if (over != below.end()) {
        const auto next = std::upper_bound(over->second.begin(), over->second.end(), t.z + 0.01);
        if (next != over->second.end()) free = *next - t.z;
      }
      if (free >= search.minClearance) clearance[c] = free;
    }
    // Parts: the free cells joined across gaps of up to two cells (the slats of a seat).
    std::map<Cell, int> part;
    int parts = 0;
    for (const auto& c : clearance) {
      if (part.count(c.first)) continue;
      std::vector<Cell> stack = {c.first};
      part[c.first] = parts;
      while (!stack.empty()) {
        const Cell at = stack.back();
        stack.pop_back();
        for (long di = -3; di <= 3; ++di)
          for (long dj = -3; dj <= 3; ++dj) {
            const Cell n{at.first + di, at.second + dj};
            if (clearance.count(n) && !part.count(n)) part[n] = parts, stack.push_back(n);
          }
      }
      ++parts;
    }
    std::vector<std::size_t> counts(std::size_t(parts), 0);
    std::vector<double> area(std::size_t(parts), 0), moment(std::size_t(parts), 0),
        free(std::size_t(parts), std::numeric_limits<double>::infinity());
    std::vector<Aabb> boxes{std::size_t(parts)};
    for (const auto& [c, p] : part) {
      const auto i = std::size_t(p);
      ++counts[i];
      area[i] += cells.at(c).area;
      moment[i] += cells.at(c).moment;
      free[i] = std::min(free[i], clearance.at(c));
      boxes[i].extend(Vec3d(double(c.first) * cell, double(c.second) * cell, 0));
      boxes[i].extend(Vec3d(double(c.first + 1) * cell, double(c.second + 1) * cell, 0));
    }
    for (std::size_t i = 0; i < std::size_t(parts); ++i) {
      const double footprint = double(counts[i]) * cell * cell;
      if (footprint < search.minArea || boxes[i].size().head<2>().minCoeff() < search.minWidth) continue;
      const double height = moment[i] / area[i];
      AffordedRegion r;
      r.category = search.category;
      r.min = Vec3d(boxes[i].min.x(), boxes[i].min.y(), height);
      r.max = Vec3d(boxes[i].max.x(), boxes[i].max.y(), height);
      r.clearance = std::isfinite(free[i]) ? free[i] : 0;
      found.push_back({r, footprint});
    }
  }
  if (!search.all && found.size() > 1) {
    const auto largest =
        std::max_element(found.begin(), found.end(), [](const Found& a, const Found& b) { return a.area < b.area; });
    found = {*largest};
  }
  std::vector<AffordedRegion> out;
  for (const auto& f : found) out.push_back(f.region);
  std::sort(out.begin(), out.end(), [](const AffordedRegion& a, const AffordedRegion& b) {
    return std::make_tuple(a.min.z(), a.min.x(), a.min.y()) < std::make_tuple(b.min.z(), b.min.x(), b.min.y());
  });
  return out;
}

}  // namespace aff
