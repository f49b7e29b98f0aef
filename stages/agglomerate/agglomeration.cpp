#include "stages/agglomerate/agglomeration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <tuple>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/binary.h"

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

AgglomeratedPair pairInfoOf(const Descriptor& desc) {
  AgglomeratedPair p;
  p.name = desc.pair;
  p.category = desc.category;
  p.query = desc.query;
  p.orientations = desc.orientations;
  p.reference = desc.reference;
  p.trainingPose = desc.trainingPose;
  p.queryDiagonal = desc.queryDiagonal;
  p.normalisers.assign(std::size_t(std::max(desc.orientations, 1)), 0.0);
  for (std::size_t k = 0; k < desc.keypoints.size(); ++k)
    p.normalisers[std::min<std::size_t>(k / std::max<std::uint32_t>(desc.perOrientation, 1),
                                        p.normalisers.size() - 1)] += desc.keypoints[k].weight;
  return p;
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

namespace {
constexpr char kMagic[8] = {'A', 'F', 'F', 'A', 'G', 'G', 'L', '\n'};
}  // namespace

void writeAgglomerated(const std::filesystem::path& path, const AgglomeratedDescriptor& d) {
  BinaryWriter out;
  out.raw(kMagic, sizeof kMagic);
  out.put(AgglomeratedDescriptor::kVersion);
  out.text(d.key);
  out.put(d.grid.cellSize);
  for (int a = 0; a < 3; ++a) out.put(d.grid.origin[a]);
  out.put(std::uint64_t(d.grid.keypointsBefore));
  out.put(std::uint32_t(d.pairs.size()));
  for (const auto& p : d.pairs) {
    out.text(p.name);
    out.text(p.category);
    out.text(p.query);
    out.put(std::uint32_t(p.orientations));
    for (int a = 0; a < 3; ++a) out.put(p.reference[a]);
    for (int k = 0; k < 16; ++k) out.put(p.trainingPose(k / 4, k % 4));
    out.put(p.queryDiagonal);
    for (double n : p.normalisers) out.put(n);
  }
  out.put(std::uint32_t(d.grid.centroids.size()));
  for (const auto& c : d.grid.centroids) {
    for (int a = 0; a < 3; ++a) out.put(c.position[a]);
    out.put(c.first);
    out.put(c.count);
  }
  out.put(std::uint32_t(d.grid.kept.size()));
  for (const auto& k : d.grid.kept) {
    out.put(k.pair);
    out.put(k.orientation);
    for (int a = 0; a < 3; ++a) out.put(k.position[a]);
    for (int a = 0; a < 3; ++a) out.put(k.provenance[a]);
    out.put(k.weight);
  }
  writeFileAtomic(path, out.bytes());
}

AgglomeratedDescriptor readAgglomerated(const std::filesystem::path& path) {
  const std::string bytes = readFile(path);
  BinaryReader in(bytes, path.string(), "agglomerated descriptor");
  if (!in.magic(kMagic, sizeof kMagic)) throw Error(path.string() + ": not an agglomerated descriptor (wrong magic)");
  std::uint32_t version = 0;
  in.get(version);
  if (version != AgglomeratedDescriptor::kVersion)
    throw Error(path.string() + ": agglomerated descriptor version " + std::to_string(version) +
                " is not supported (this build reads " + std::to_string(AgglomeratedDescriptor::kVersion) +
                "); agglomerate again");
  AgglomeratedDescriptor d;
  d.key = in.text();
  in.get(d.grid.cellSize);
  for (int a = 0; a < 3; ++a) in.get(d.grid.origin[a]);
  std::uint64_t before = 0;
  in.get(before);
  d.grid.keypointsBefore = std::size_t(before);
  std::uint32_t pairs = 0;
  in.get(pairs);
  for (std::uint32_t i = 0; i < pairs; ++i) {
    AgglomeratedPair p;
    p.name = in.text();
    p.category = in.text();
    p.query = in.text();
    std::uint32_t o = 0;
    in.get(o);
    if (o == 0 || o > 360)
      throw Error(path.string() + ": pair " + p.name + " has " + std::to_string(o) + " orientations");
    p.orientations = int(o);
    for (int a = 0; a < 3; ++a) in.get(p.reference[a]);
    for (int k = 0; k < 16; ++k) in.get(p.trainingPose(k / 4, k % 4));
    in.get(p.queryDiagonal);
    if (!std::isfinite(p.queryDiagonal) || p.queryDiagonal < 0 || !p.trainingPose.allFinite() ||
        !p.reference.allFinite())
      throw Error(path.string() + ": pair " + p.name + " has a non-finite pose or reference");
    p.normalisers.resize(o);
    for (auto& n : p.normalisers) in.get(n);
    d.pairs.push_back(std::move(p));
  }
  std::uint32_t centroids = 0, kept = 0;
  in.get(centroids);
  d.grid.centroids.resize(centroids);
  for (auto& c : d.grid.centroids) {
    for (int a = 0; a < 3; ++a) in.get(c.position[a]);
    in.get(c.first);
    in.get(c.count);
  }
  in.get(kept);
  d.grid.kept.resize(kept);
  for (auto& k : d.grid.kept) {
    in.get(k.pair);
    in.get(k.orientation);
    for (int a = 0; a < 3; ++a) in.get(k.position[a]);
    for (int a = 0; a < 3; ++a) in.get(k.provenance[a]);
    in.get(k.weight);
    if (k.pair >= pairs || k.orientation >= d.pairs[k.pair].orientations)
      throw Error(path.string() + ": a kept keypoint refers to a pair or orientation that is not listed");
  }
  for (const auto& c : d.grid.centroids)
    if (std::uint64_t(c.first) + c.count > kept)
      throw Error(path.string() + ": a centroid's keypoint range is out of bounds");
  if (in.remaining()) throw Error(path.string() + ": " + std::to_string(in.remaining()) + " unexpected trailing bytes");
  return d;
}

}  // namespace aff
