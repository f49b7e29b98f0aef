#include "stages/predict/predictor.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "pipeline/core/error.h"
#include "pipeline/spatial/morton.h"

namespace aff {
namespace {

// a_k and b_k of the kernel for weight w.
void kernelOf(const ScoreOptions& o, float w, float& a, float& b) {
  if (o.kernel == ScoreKernel::Authors) {
    const double sigma = 0.4 * (1.0 + w);
    a = w;
    b = float(1.0 / (2.0 * sigma * sigma));
  } else {
    const double sigma = std::max(double(w), o.paperMinSigma);
    a = float(w / (std::sqrt(2.0 * M_PI) * sigma));
    b = float(1.0 / (2.0 * sigma * sigma));
  }
}

void addKeypoint(PredictorModel& m, const ScoreOptions& o, const Vec3f& provenance, float weight, std::uint32_t slot) {
  float a = 0, b = 0;
  kernelOf(o, weight, a, b);
  const double length2 = double(provenance.squaredNorm());
  m.provenance.push_back(provenance);
  m.coefficient.push_back(a);
  // D_k^2 = |v - p_k|^2 / |p_k|^2, so the 1 / |p_k|^2 folds into the rate. A zero provenance vector
  // cannot occur on an IBS (it lies strictly between the objects); guard anyway.
  m.rate.push_back(float(double(b) / std::max(length2, 1e-24)));
  m.slot.push_back(slot);
  m.normaliser[slot] += a;
}

void assignSlots(PredictorModel& m) {
  m.slotOffset.clear();
  m.slots = 0;
  for (const auto& p : m.pairs) {
    m.slotOffset.push_back(m.slots);
    m.slots += std::uint32_t(p.orientations);
  }
  m.normaliser.assign(m.slots, 0.0);
}

// The centroids in Morton order of their cells: consecutive queries are then neighbours in space,
// which is what the searches' warm starts need (the file's x-then-y-then-z order jumps ~10 cm).
std::vector<std::uint32_t> spatialOrder(const Agglomerated& grid) {
  std::vector<std::uint64_t> code(grid.centroids.size());
  for (std::size_t i = 0; i < code.size(); ++i) {
    const Vec3f cell = (grid.centroids[i].position - grid.origin) / float(grid.cellSize);
    auto axis = [&](int a) { return std::uint32_t(std::clamp(cell[a], 0.f, 2097151.f)); };
    code[i] = mortonCode(axis(0), axis(1), axis(2));
  }
  std::vector<std::uint32_t> order(code.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return code[a] < code[b]; });
  return order;
}

float largestDiagonal(const std::vector<AgglomeratedPair>& pairs) {
  double d = 0;
  for (const auto& p : pairs) d = std::max(d, p.queryDiagonal);
  return float(d);
}

}  // namespace

PredictorModel compileAgglomerated(const AgglomeratedDescriptor& d, const ScoreOptions& options) {
  if (d.grid.centroids.empty()) throw Error("the agglomerated descriptor has no centroids");
  PredictorModel m;
  m.pairs = d.pairs;
  assignSlots(m);
  m.centroids.reserve(d.grid.centroids.size());
  m.begin.reserve(d.grid.centroids.size() + 1);
  for (const std::uint32_t i : spatialOrder(d.grid)) {
    const Centroid& c = d.grid.centroids[i];
    m.centroids.push_back(c.position);
    m.begin.push_back(std::uint32_t(m.provenance.size()));
    for (std::uint32_t i = c.first; i < c.first + c.count; ++i) {
      const KeptKeypoint& k = d.grid.kept[i];
      addKeypoint(m, options, k.provenance, k.weight, m.slotOffset[k.pair] + k.orientation);
    }
  }
  m.begin.push_back(std::uint32_t(m.provenance.size()));
  m.searchRadius = float(options.radiusScale) * largestDiagonal(m.pairs);
  return m;
}

PredictorModel compileSingle(const Descriptor& d, const ScoreOptions& options, float searchRadius) {
  if (d.keypoints.empty()) throw Error("descriptor '" + d.pair + "' has no keypoints");
  PredictorModel m;
  m.pairs = {pairInfoOf(d)};
  assignSlots(m);
  const std::uint32_t per = std::max<std::uint32_t>(d.perOrientation, 1);
  for (std::size_t k = 0; k < d.keypoints.size(); ++k) {
    const Keypoint& kp = d.keypoints[k];
    m.centroids.push_back(kp.position);
    m.begin.push_back(std::uint32_t(m.provenance.size()));
    addKeypoint(m, options, kp.provenance, kp.weight, std::min<std::uint32_t>(std::uint32_t(k / per), m.slots - 1));
  }
  m.begin.push_back(std::uint32_t(m.provenance.size()));
  m.searchRadius = searchRadius > 0 ? searchRadius : float(options.radiusScale) * largestDiagonal(m.pairs);
  return m;
}

void scoreTestPoint(const PredictorModel& m, const TestVectorSearch& search, const Vec3f& t, std::uint32_t self,
                    ScoreScratch& scratch, float* scores) {
  const std::size_t n = m.centroids.size();
  scratch.nearest.resize(n);
  scratch.sums.assign(m.slots, 0.0);
  search.nearest(t, self, m.searchRadius, m.centroids.data(), n, scratch.nearest.data());
  double* sums = scratch.sums.data();
  // In blocks of centroids whose keypoints fit a small buffer: the exponents first, then one
  // vectorised exp (Eigen's) over the block, then the sums in keypoint order (so any thread count
  // adds the same terms in the same order).
  constexpr std::uint32_t kBlock = 2048;
  scratch.terms.resize(kBlock);
  float* terms = scratch.terms.data();
  for (std::size_t j = 0; j < n;) {
    const std::uint32_t first = m.begin[j];
    std::uint32_t count = 0;
    for (; j < n && (count == 0 || m.begin[j + 1] - first <= kBlock); ++j) {
      const Vec3f v = search.position(scratch.nearest[j]) - (t + m.centroids[j]);
      if (m.begin[j + 1] - first > scratch.terms.size()) {  // one centroid larger than a block
        scratch.terms.resize(m.begin[j + 1] - first);
        terms = scratch.terms.data();
      }
      for (std::uint32_t k = m.begin[j]; k < m.begin[j + 1]; ++k)
        terms[k - first] = -m.rate[k] * squaredDistance(v, m.provenance[k]);
      count = m.begin[j + 1] - first;
    }
    Eigen::Map<Eigen::ArrayXf> block(terms, Eigen::Index(count));
    block = block.exp();
    for (std::uint32_t i = 0; i < count; ++i) sums[m.slot[first + i]] += double(m.coefficient[first + i] * terms[i]);
  }
  for (std::uint32_t s = 0; s < m.slots; ++s)
    scores[s] = m.normaliser[s] > 0 ? float(std::min(1.0, sums[s] / m.normaliser[s])) : 0.f;
}

Mat4d predictedPose(const AgglomeratedPair& pair, int orientation, const Vec3f& t) {
  const double angle = 2.0 * M_PI * orientation / std::max(pair.orientations, 1);
  Eigen::Affine3d a = Eigen::Translation3d(t.cast<double>()) * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) *
                      Eigen::Translation3d(-pair.reference.cast<double>());
  return a.matrix() * pair.trainingPose;
}

std::vector<std::uint32_t> selectTestPoints(std::size_t n, std::size_t count, std::uint64_t seed) {
  count = std::min(count, n);
  std::vector<std::uint32_t> index(n);
  std::iota(index.begin(), index.end(), 0u);
  std::mt19937_64 rng(seed);
  for (std::size_t i = 0; i < count; ++i) std::swap(index[i], index[i + std::size_t(rng() % (n - i))]);
  index.resize(count);
  std::sort(index.begin(), index.end());
  return index;
}

}  // namespace aff
