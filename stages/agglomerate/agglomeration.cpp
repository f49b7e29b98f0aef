#include "stages/agglomerate/agglomeration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>

#include "pipeline/core/error.h"

namespace aff {

Agglomerated agglomerate(const std::vector<Descriptor>& descriptors, double cell, AgglomerationKey keyKind) {
  if (!(cell > 0)) throw Error("agglomeration needs a cell size > 0 (got " + std::to_string(cell) + ")");
  struct Entry {
    std::array<std::int64_t, 3> cell;
    std::uint32_t key;  // affordance, or affordance * orientations + orientation
    double distance;    // to the cell centre
    std::uint32_t pair;
    std::uint16_t orientation;
    std::uint32_t index;
  };
  std::vector<Entry> entries;
  Agglomerated out;
  out.cellSize = cell;
  // The grid covers the bounding box of every keypoint, its first cell starting at the box's corner.
  Vec3d lo = Vec3d::Constant(std::numeric_limits<double>::infinity());
  for (const auto& d : descriptors)
    for (const auto& k : d.keypoints) lo = lo.cwiseMin(k.position.cast<double>());
  out.origin = lo.cast<float>();
  for (std::uint32_t p = 0; p < descriptors.size(); ++p) {
    const Descriptor& d = descriptors[p];
    if (d.keypoints.empty()) throw Error("descriptor of '" + d.pair + "' has no keypoints");
    for (std::uint32_t i = 0; i < d.keypoints.size(); ++i) {
      const Vec3f& x = d.keypoints[i].position;
      Entry e;
      for (int a = 0; a < 3; ++a) e.cell[std::size_t(a)] = std::int64_t(std::floor((double(x[a]) - lo[a]) / cell));
      const Vec3d centre = lo + cell * Vec3d(double(e.cell[0]) + 0.5, double(e.cell[1]) + 0.5, double(e.cell[2]) + 0.5);
      e.distance = (x.cast<double>() - centre).norm();
      e.pair = p;
      e.orientation = std::uint16_t(i / std::max<std::uint32_t>(1, d.perOrientation));
      e.key = keyKind == AgglomerationKey::Affordance ? p : p * 65536u + e.orientation;
      e.index = i;
      entries.push_back(e);
    }
  }
  out.keypointsBefore = entries.size();
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.cell, a.key, a.distance, a.pair, a.orientation, a.index) <
           std::tie(b.cell, b.key, b.distance, b.pair, b.orientation, b.index);
  });
  for (std::size_t i = 0; i < entries.size();) {
    Centroid c;
    c.first = std::uint32_t(out.kept.size());
    Vec3d sum = Vec3d::Zero();
    std::size_t j = i;
    while (j < entries.size() && entries[j].cell == entries[i].cell) {
      const Entry& best = entries[j];  // the first of each key is the closest to the centre
      const Keypoint& k = descriptors[best.pair].keypoints[best.index];
      out.kept.push_back({best.pair, best.orientation, k.position, k.provenance, k.weight});
      sum += k.position.cast<double>();
      std::size_t next = j;
      while (next < entries.size() && entries[next].cell == entries[i].cell && entries[next].key == best.key) ++next;
      j = next;
    }
    c.count = std::uint32_t(out.kept.size()) - c.first;
    c.position = (sum / double(c.count)).cast<float>();
    out.centroids.push_back(c);
    i = j;
  }
  return out;
}

AgglomeratedDescriptor makeAgglomeratedDescriptor(const std::vector<Descriptor>& descriptors, Agglomerated grid,
                                                  AgglomerationKey key) {
  AgglomeratedDescriptor d;
  d.key = key == AgglomerationKey::Affordance ? "affordance" : "affordance_orientation";
  for (const auto& desc : descriptors) {
    d.pairs.push_back(pairInfoOf(desc));
    std::fill(d.pairs.back().normalisers.begin(), d.pairs.back().normalisers.end(), 0.0);
  }
  for (const auto& k : grid.kept) d.pairs[k.pair].normalisers[k.orientation] += k.weight;
  d.grid = std::move(grid);
  return d;
}

}  // namespace aff
