#include "pipeline/io/descriptor_io.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/binary.h"

namespace aff {
namespace {

constexpr BinaryFormat kDescriptorFormat{
    {'A', 'F', 'F', 'D', 'E', 'S', 'C', '\n'}, kDescriptorVersion, "affordance descriptor", "retrain it"};
constexpr BinaryFormat kAgglomeratedFormat{
    {'A', 'F', 'F', 'A', 'G', 'G', 'L', '\n'}, kAgglomeratedVersion, "agglomerated descriptor", "agglomerate again"};

// Bytes per record, as written below: position, provenance (3 floats each), weight.
constexpr std::size_t kKeypointBytes = 7 * sizeof(float);
constexpr std::size_t kCentroidBytes = 3 * sizeof(float) + 2 * sizeof(std::uint32_t);
constexpr std::size_t kKeptBytes = sizeof(std::uint32_t) + sizeof(std::uint16_t) + kKeypointBytes;
// The smallest pair record: three empty names, orientations, reference, pose, diagonal, one
// normaliser, an empty weight list.
constexpr std::size_t kPairBytes = 3 * 4 + 4 + 3 * sizeof(float) + 16 * sizeof(double) + 2 * sizeof(double) + 4;

void putVec(BinaryWriter& out, const Vec3f& v) {
  for (int a = 0; a < 3; ++a) out.put(v[a]);
}
void getVec(BinaryReader& in, Vec3f& v) {
  for (int a = 0; a < 3; ++a) in.get(v[a]);
}
void putPose(BinaryWriter& out, const Mat4d& m) {
  for (int k = 0; k < 16; ++k) out.put(m(k / 4, k % 4));
}
void getPose(BinaryReader& in, Mat4d& m) {
  for (int k = 0; k < 16; ++k) in.get(m(k / 4, k % 4));
}

// Value checks shared by both readers; `what` names the record ("pair Place-mug", "keypoint 17").
void require(const BinaryReader& in, bool ok, const std::string& what, const std::string& problem) {
  if (!ok) throw Error(in.name() + ": " + what + " " + problem);
}
void checkOrientations(const BinaryReader& in, std::uint32_t o, const std::string& what) {
  require(in, o >= 1 && o <= 360, what, "has " + std::to_string(o) + " orientations (allowed: 1 to 360)");
}
void checkPoseData(const BinaryReader& in, const Mat4d& pose, double diagonal, const Vec3f& reference,
                   const std::string& what) {
  require(in, pose.allFinite(), what, "has a non-finite training pose");
  require(in, std::isfinite(diagonal) && diagonal > 0, what,
          "has query diagonal " + std::to_string(diagonal) + " (allowed: a finite number > 0)");
  require(in, reference.allFinite(), what, "has a non-finite reference point");
}
// How far, metres, a keypoint, a provenance vector or a centroid may reach from the reference point:
// far beyond any object (RAD is the query's diagonal), and far enough inside float range that
// distances to them never overflow.
constexpr float kMaxReach = 1000.f;
bool withinReach(const Vec3f& v) { return v.allFinite() && v.cwiseAbs().maxCoeff() <= kMaxReach; }
void checkKeypoint(const BinaryReader& in, const Vec3f& position, const Vec3f& provenance, float weight,
                   const std::string& what) {
  require(in, position.allFinite() && provenance.allFinite(), what, "has a non-finite position or provenance vector");
  require(in, withinReach(position) && withinReach(provenance), what,
          "has a position or provenance vector beyond 1000 m of the reference point");
  require(in, weight >= 0.f && weight <= 1.f, what,
          "has weight " + std::to_string(weight) + " (allowed: a number in [0, 1])");
}

}  // namespace

void writeDescriptor(const std::filesystem::path& path, const Descriptor& d) {
  BinaryWriter out;
  out.header(kDescriptorFormat);
  out.text(d.pair);
  out.text(d.category);
  out.text(d.query);
  putPose(out, d.trainingPose);
  out.put(d.queryDiagonal);
  putVec(out, d.reference);
  out.put(std::uint32_t(d.orientations));
  out.put(d.perOrientation);
  for (const auto& kp : d.keypoints) {
    putVec(out, kp.position);
    putVec(out, kp.provenance);
    out.put(kp.weight);
  }
  writeFileAtomic(path, out.bytes());
}

Descriptor readDescriptor(const std::filesystem::path& path) {
  const std::string bytes = readFile(path);
  BinaryReader in(bytes, path.string(), kDescriptorFormat.what);
  in.header(kDescriptorFormat);
  Descriptor d;
  d.pair = in.text();
  d.category = in.text();
  d.query = in.text();
  require(in, !d.pair.empty(), "the descriptor", "has no pair name");
  getPose(in, d.trainingPose);
  in.get(d.queryDiagonal);
  getVec(in, d.reference);
  checkPoseData(in, d.trainingPose, d.queryDiagonal, d.reference, "pair " + d.pair);
  std::uint32_t orientations = 0;
  in.get(orientations);
  in.get(d.perOrientation);
  checkOrientations(in, orientations, "pair " + d.pair);
  d.orientations = int(orientations);
  const std::uint64_t count = std::uint64_t(orientations) * d.perOrientation;
  if (count * kKeypointBytes != in.remaining())
    throw Error(path.string() + ": descriptor holds " + std::to_string(in.remaining()) +
                " bytes of keypoints, expected " + std::to_string(count * kKeypointBytes));
  d.keypoints.resize(count);
  for (std::size_t k = 0; k < d.keypoints.size(); ++k) {
    Keypoint& kp = d.keypoints[k];
    getVec(in, kp.position);
    getVec(in, kp.provenance);
    in.get(kp.weight);
    checkKeypoint(in, kp.position, kp.provenance, kp.weight, "keypoint " + std::to_string(k));
  }
  return d;
}

void writeAgglomerated(const std::filesystem::path& path, const AgglomeratedDescriptor& d) {
  BinaryWriter out;
  out.header(kAgglomeratedFormat);
  out.text(d.key);
  out.put(d.grid.cellSize);
  putVec(out, d.grid.origin);
  out.put(std::uint64_t(d.grid.keypointsBefore));
  out.put(std::uint32_t(d.pairs.size()));
  for (const auto& p : d.pairs) {
    out.text(p.name);
    out.text(p.category);
    out.text(p.query);
    out.put(std::uint32_t(p.orientations));
    putVec(out, p.reference);
    putPose(out, p.trainingPose);
    out.put(p.queryDiagonal);
    for (double n : p.normalisers) out.put(n);
    out.put(std::uint32_t(p.weights.size()));
    for (float w : p.weights) out.put(w);
  }
  out.put(std::uint32_t(d.grid.centroids.size()));
  for (const auto& c : d.grid.centroids) {
    putVec(out, c.position);
    out.put(c.first);
    out.put(c.count);
  }
  out.put(std::uint32_t(d.grid.kept.size()));
  for (const auto& k : d.grid.kept) {
    out.put(k.pair);
    out.put(k.orientation);
    putVec(out, k.position);
    putVec(out, k.provenance);
    out.put(k.weight);
  }
  writeFileAtomic(path, out.bytes());
}

AgglomeratedDescriptor readAgglomerated(const std::filesystem::path& path) {
  const std::string bytes = readFile(path);
  BinaryReader in(bytes, path.string(), kAgglomeratedFormat.what);
  in.header(kAgglomeratedFormat);
  AgglomeratedDescriptor d;
  d.key = in.text();
  require(in, d.key == "affordance" || d.key == "affordance_orientation", "the key",
          "'" + d.key + "' is not one of affordance, affordance_orientation");
  in.get(d.grid.cellSize);
  require(in, std::isfinite(d.grid.cellSize) && d.grid.cellSize > 0, "the cell size",
          std::to_string(d.grid.cellSize) + " is not a finite number > 0");
  getVec(in, d.grid.origin);
  require(in, d.grid.origin.allFinite(), "the grid origin", "is not finite");
  std::uint64_t before = 0;
  in.get(before);
  d.grid.keypointsBefore = std::size_t(before);
  std::uint32_t pairs = 0;
  in.get(pairs);
  in.expect(pairs, kPairBytes, "pairs");
  for (std::uint32_t i = 0; i < pairs; ++i) {
    AgglomeratedPair p;
    p.name = in.text();
    p.category = in.text();
    p.query = in.text();
    const std::string what = "pair " + std::to_string(i) + " (" + p.name + ")";
    require(in, !p.name.empty(), what, "has no name");
    std::uint32_t o = 0;
    in.get(o);
    checkOrientations(in, o, what);
    p.orientations = int(o);
    getVec(in, p.reference);
    getPose(in, p.trainingPose);
    in.get(p.queryDiagonal);
    checkPoseData(in, p.trainingPose, p.queryDiagonal, p.reference, what);
    in.expect(o, sizeof(double), "normalisers");
    p.normalisers.resize(o);
    for (auto& n : p.normalisers) {
      in.get(n);
      require(in, std::isfinite(n) && n >= 0, what, "has normaliser " + std::to_string(n) + " (allowed: finite, >= 0)");
    }
    std::uint32_t weights = 0;
    in.get(weights);
    in.expect(weights, sizeof(float), "trained weights");
    p.weights.resize(weights);
    for (auto& w : p.weights) {
      in.get(w);
      require(in, w >= 0.f && w <= 1.f, what,
              "has trained weight " + std::to_string(w) + " (allowed: a number in [0, 1])");
    }
    d.pairs.push_back(std::move(p));
  }
  std::uint32_t centroids = 0, kept = 0;
  in.get(centroids);
  in.expect(centroids, kCentroidBytes, "centroids");
  d.grid.centroids.resize(centroids);
  std::uint64_t next = 0;  // the centroids' ranges tile the kept keypoints in order
  for (std::size_t i = 0; i < d.grid.centroids.size(); ++i) {
    Centroid& c = d.grid.centroids[i];
    getVec(in, c.position);
    in.get(c.first);
    in.get(c.count);
    const std::string what = "centroid " + std::to_string(i);
    require(in, c.position.allFinite(), what, "has a non-finite position");
    require(in, withinReach(c.position), what, "lies beyond 1000 m of the reference point");
    require(in, c.first == next && c.count > 0, what,
            "holds keypoints " + std::to_string(c.first) + " + " + std::to_string(c.count) + " (expected " +
                std::to_string(next) + " + at least 1)");
    next += c.count;
  }
  in.get(kept);
  require(in, next == kept, "the centroids",
          "hold " + std::to_string(next) + " keypoints, the file lists " + std::to_string(kept));
  require(in, kept <= before, "the kept keypoints",
          "number " + std::to_string(kept) + ", more than the " + std::to_string(before) + " before agglomeration");
  in.expect(kept, kKeptBytes, "kept keypoints");
  d.grid.kept.resize(kept);
  std::vector<std::vector<double>> sums(d.pairs.size());
  std::vector<std::vector<std::size_t>> counts(d.pairs.size());
  for (std::size_t p = 0; p < d.pairs.size(); ++p) {
    sums[p].assign(d.pairs[p].normalisers.size(), 0.0);
    counts[p].assign(d.pairs[p].normalisers.size(), 0);
  }
  for (std::size_t i = 0; i < d.grid.kept.size(); ++i) {
    KeptKeypoint& k = d.grid.kept[i];
    in.get(k.pair);
    in.get(k.orientation);
    getVec(in, k.position);
    getVec(in, k.provenance);
    in.get(k.weight);
    const std::string what = "kept keypoint " + std::to_string(i);
    require(in, k.pair < pairs && k.orientation < d.pairs[k.pair].orientations, what,
            "refers to pair " + std::to_string(k.pair) + ", orientation " + std::to_string(k.orientation) +
                ", which is not listed");
    checkKeypoint(in, k.position, k.provenance, k.weight, what);
    sums[k.pair][k.orientation] += k.weight;
    ++counts[k.pair][k.orientation];
  }
  if (in.remaining()) throw Error(path.string() + ": " + std::to_string(in.remaining()) + " unexpected trailing bytes");
  // A normaliser is the sum of its slot's kept weights (in kept order, as agglomeration adds them);
  // one that is not would scale that slot's every score.
  for (std::size_t p = 0; p < d.pairs.size(); ++p)
    for (std::size_t o = 0; o < sums[p].size(); ++o) {
      const double n = d.pairs[p].normalisers[o];
      require(in, std::abs(n - sums[p][o]) <= 1e-6 * std::max(1.0, sums[p][o]),
              "pair " + std::to_string(p) + " (" + d.pairs[p].name + ")",
              "has normaliser " + std::to_string(n) + " in orientation " + std::to_string(o) +
                  ", but its kept keypoints' weights sum to " + std::to_string(sums[p][o]));
    }
  // The kept keypoints of an orientation are some of the trained ones: no more of them, no more weight.
  for (std::size_t p = 0; p < d.pairs.size(); ++p) {
    double trained = 0;
    for (float w : d.pairs[p].weights) trained += w;
    for (std::size_t o = 0; o < sums[p].size(); ++o)
      require(in, counts[p][o] <= d.pairs[p].weights.size() && sums[p][o] <= trained + 1e-6 * std::max(1.0, trained),
              "pair " + std::to_string(p) + " (" + d.pairs[p].name + ")",
              "keeps " + std::to_string(counts[p][o]) + " keypoints of weight " + std::to_string(sums[p][o]) +
                  " in orientation " + std::to_string(o) + ", more than its " +
                  std::to_string(d.pairs[p].weights.size()) + " trained keypoints of weight " +
                  std::to_string(trained));
  }
  return d;
}

std::string agglomeratedName(double cellSize) {
  char name[48];
  std::snprintf(name, sizeof name, "agglomerated_%.4f", cellSize);
  return name;
}

std::optional<double> cellSizeOfAgglomeratedName(const std::string& name) {
  const std::string prefix = "agglomerated_";
  if (name.compare(0, prefix.size(), prefix) != 0 || name.size() == prefix.size()) return std::nullopt;
  char* end = nullptr;
  const double e = std::strtod(name.c_str() + prefix.size(), &end);
  if (*end != '\0' || !(e > 0) || agglomeratedName(e) != name) return std::nullopt;
  return e;
}

}  // namespace aff
