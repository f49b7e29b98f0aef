#include "stages/predict/predictor.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "pipeline/core/error.h"
#include "pipeline/core/float_env.h"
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
    // The printed Eq. 3: each term the Gaussian density of width w_k, 1 / sqrt(2 pi w_k^2), with no
    // other weight (so the smallest weights, the narrowest windows, count the most).
    const double sigma = std::max(double(w), o.paperMinSigma);
    a = float(1.0 / (std::sqrt(2.0 * M_PI) * sigma));
    b = float(1.0 / (2.0 * sigma * sigma));
  }
}

void addKeypoint(PredictorModel& m, const ScoreOptions& o, const Vec3f& provenance, float weight, std::uint32_t slot) {
  float a = 0, b = 0;
  kernelOf(o, weight, a, b);
  const double length2 = double(provenance.squaredNorm());
  // D_k^2 = |v - p_k|^2 / |p_k|^2, so the 1 / |p_k|^2 folds into the rate. A zero provenance vector
  // cannot occur on an IBS (it lies strictly between the objects); guard anyway.
  m.kept.push_back({provenance, float(double(b) / std::max(length2, 1e-24)), a, slot, 0.0});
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

// The order the centroids are scored in (see predictor.h): tiers by the share of their slots' mass
// they carry, largest first, then, last of all, the centroids beyond 0.8 of the search radius (their
// queries are the ones that most often find the nearest scene point outside the search region and
// need Embree's ball-constrained search, at about 30 walks' cost); each tier in Morton order of the
// centroids' cells (consecutive queries are then neighbours in space, which the searches' warm
// starts need).
std::vector<std::uint32_t> scoringOrder(const std::vector<Vec3f>& positions, const std::vector<double>& share,
                                        float cell, float searchRadius) {
  const std::size_t n = positions.size();
  Vec3f lo = Vec3f::Constant(std::numeric_limits<float>::max());
  for (const auto& p : positions) lo = lo.cwiseMin(p);
  std::vector<std::uint64_t> code(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3f c = (positions[i] - lo) / cell;
    auto axis = [&](int a) { return std::uint32_t(std::clamp(c[a], 0.f, 2097151.f)); };
    code[i] = mortonCode(axis(0), axis(1), axis(2));
  }
  auto morton = [&](std::uint32_t a, std::uint32_t b) { return code[a] < code[b]; };
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return share[a] > share[b]; });
  // Measured on the benchmark room (85 pairs, 1 cm, threshold 0.7): 22 % of the centroids are searched
  // with these tiers, 21 % with a full sort by share (but no locality), 32 % in Morton order alone.
  const std::size_t bounds[] = {0, n / 20, n * 3 / 20, n};
  for (int t = 0; t < 3; ++t)
    std::stable_sort(order.begin() + std::ptrdiff_t(bounds[t]), order.begin() + std::ptrdiff_t(bounds[t + 1]), morton);
  // There, the far tier halves the constrained searches (from 442 to 189 per test point).
  const float far = 0.8f * searchRadius;
  const auto last =
      std::stable_partition(order.begin(), order.end(), [&](std::uint32_t i) { return positions[i].norm() <= far; });
  std::stable_sort(last, order.end(), morton);
  return order;
}

float largestDiagonal(const std::vector<AgglomeratedPair>& pairs) {
  double d = 0;
  for (const auto& p : pairs) d = std::max(d, p.queryDiagonal);
  return float(d);
}

// Puts a model compiled in file order into scoring order, and sums the normalisers and the running
// sums `through` in that order.
void orderForScoring(PredictorModel& m, float cell) {
  std::vector<double> share(m.centroids.size(), 0.0);
  for (std::size_t j = 0; j < m.centroids.size(); ++j)
    for (std::uint32_t k = m.begin[j]; k < m.begin[j + 1]; ++k)
      share[j] += m.kept[k].coefficient / std::max(m.normaliser[m.kept[k].slot], 1e-300);
  PredictorModel ordered;
  ordered.centroids.reserve(m.centroids.size());
  ordered.begin.reserve(m.begin.size());
  ordered.kept.reserve(m.kept.size());
  ordered.slot.reserve(m.slot.size());
  ordered.normaliser.assign(m.slots, 0.0);
  for (const std::uint32_t j : scoringOrder(m.centroids, share, cell, m.searchRadius)) {
    ordered.centroids.push_back(m.centroids[j]);
    ordered.begin.push_back(std::uint32_t(ordered.kept.size()));
    for (std::uint32_t k = m.begin[j]; k < m.begin[j + 1]; ++k) {
      ScoringKeypoint kp = m.kept[k];
      ordered.normaliser[kp.slot] += kp.coefficient;
      kp.through = ordered.normaliser[kp.slot];
      ordered.kept.push_back(kp);
      ordered.slot.push_back(kp.slot);
    }
  }
  ordered.begin.push_back(std::uint32_t(ordered.kept.size()));
  m.centroids = std::move(ordered.centroids);
  m.begin = std::move(ordered.begin);
  m.kept = std::move(ordered.kept);
  m.slot = std::move(ordered.slot);
  m.normaliser = std::move(ordered.normaliser);
  m.divisor = m.normaliser;
}

// Scoring's part of a search: each answer's exponents -b_k D_k^2, computed as the search hands the
// answer over, so that they overlap the search for the next one (a chain of dependent loads that
// leaves the processor room). Only the keypoints of live slots are kept (an abandoned slot's sum is
// never read: a quarter of the keypoints of the centroids searched, on the benchmark room); every
// keypoint is written and the count moves past the live ones, so no branch waits on a slot's state.
struct Exponents final : NearestSink {
  const PredictorModel& m;
  const std::uint32_t* active;  // the batch's centroids
  Vec3f t;
  const std::uint8_t* dead;  // per slot, or null: every keypoint counts
  std::uint32_t* kept;       // out: the keypoints scored, in order
  float* terms;              // out: their exponents
  std::uint32_t scored = 0;  // how many
  std::uint32_t last = 0;    // the last answer, where the next batch starts

  Exponents(const PredictorModel& model, const std::uint32_t* a, const Vec3f& testPoint, const std::uint8_t* d,
            std::uint32_t* k, float* e)
      : m(model), active(a), t(testPoint), dead(d), kept(k), terms(e) {}

  void take(std::size_t i, std::uint32_t index, const Vec3f& position) override {
    const std::uint32_t c = active[i];
    const Vec3f v = position - (t + m.centroids[c]);
    for (std::uint32_t k = m.begin[c]; k < m.begin[c + 1]; ++k) {
      kept[scored] = k;
      terms[scored] = -m.kept[k].rate * squaredDistance(v, m.kept[k].provenance);
      scored += dead ? std::uint32_t(dead[m.slot[k]] ^ 1) : 1u;
    }
    last = index;
  }
};

}  // namespace

void ScoreOptions::declare(OptionTable& o) {
  o.bindChoice("kernel", &kernel, {{"authors", ScoreKernel::Authors}, {"paper", ScoreKernel::Paper}},
               "authors: sigma = 0.4 (1 + w), bounded in [0, 1]; paper: Eq. 3 with sigma = w clamped at "
               "paper_min_sigma, normalised by its largest value.");
  o.bindChoice(
      "normaliser", &normaliser, {{"kept", ScoreNormaliser::Kept}, {"trained", ScoreNormaliser::Trained}},
      "What a (pair, orientation)'s kernel sum is divided by: kept: the weights of the keypoints agglomeration "
      "kept for it (scores reach 1 where those match); trained: of all the pair's trained keypoints, the "
      "paper's N^k (a pair that lost keypoints scores lower). The same for mode single.");
  o.bind("paper_min_sigma", &paperMinSigma, "The paper kernel's lower clamp on sigma = w.").greaterThan(0).atMost(10);
  o.bind("search_radius_scale", &radiusScale,
         "Search region: a ball around the test point of this times the largest query bounding-box diagonal (the "
         "authors' code: 0.5).")
      .greaterThan(0)
      .atMost(10);
}

void ScoreOptions::check() const {
  checkBoundOptions(*this, "score options");
  if (!(singleOrderCell > 0) || !std::isfinite(singleOrderCell))
    throw Error("score options: singleOrderCell: " + std::to_string(singleOrderCell) +
                " is out of range (allowed: a finite number > 0)");
}

PredictorModel compileAgglomerated(const AgglomeratedDescriptor& d, const ScoreOptions& options) {
  options.check();
  if (d.grid.centroids.empty()) throw Error("the agglomerated descriptor has no centroids");
  PredictorModel m;
  m.pairs = d.pairs;
  assignSlots(m);
  m.searchRadius = float(options.radiusScale) * largestDiagonal(m.pairs);
  for (const Centroid& c : d.grid.centroids) {
    m.centroids.push_back(c.position);
    m.begin.push_back(std::uint32_t(m.kept.size()));
    for (std::uint32_t i = c.first; i < c.first + c.count; ++i) {
      const KeptKeypoint& k = d.grid.kept[i];
      addKeypoint(m, options, k.provenance, k.weight, m.slotOffset[k.pair] + k.orientation);
    }
  }
  m.begin.push_back(std::uint32_t(m.kept.size()));
  orderForScoring(m, float(d.grid.cellSize));
  if (options.normaliser == ScoreNormaliser::Trained)
    for (std::size_t p = 0; p < m.pairs.size(); ++p) {
      if (m.pairs[p].weights.empty())
        throw Error("pair '" + m.pairs[p].name + "' of the agglomerated descriptor lists no trained weights");
      double all = 0;
      for (const float w : m.pairs[p].weights) {
        float a = 0, b = 0;
        kernelOf(options, w, a, b);
        all += a;
      }
      for (int o = 0; o < m.pairs[p].orientations; ++o) {
        const std::uint32_t s = m.slotOffset[p] + std::uint32_t(o);
        m.divisor[s] = std::max(all, m.normaliser[s]);  // equal, not below, where every keypoint was kept
      }
    }
  return m;
}

std::vector<SearchReach> searchReachOf(const PredictorModel& m) {
  std::vector<SearchReach> out(m.pairs.size());
  std::vector<double> mass(m.pairs.size(), 0.0), beyond(m.pairs.size(), 0.0);
  std::vector<std::uint32_t> pairOfSlot(m.slots, 0);
  for (std::size_t p = 0; p < m.pairs.size(); ++p) {
    out[p].pair = m.pairs[p].name;
    for (int o = 0; o < m.pairs[p].orientations; ++o)
      pairOfSlot.at(m.slotOffset[p] + std::uint32_t(o)) = std::uint32_t(p);
  }
  for (std::size_t j = 0; j < m.centroids.size(); ++j)
    for (std::uint32_t k = m.begin[j]; k < m.begin[j + 1]; ++k) {
      const ScoringKeypoint& kp = m.kept[k];
      const std::uint32_t p = pairOfSlot[kp.slot];
      const float reach = (m.centroids[j] + kp.provenance).norm();
      mass[p] += kp.coefficient;
      out[p].reach = std::max(out[p].reach, reach);
      if (reach > m.searchRadius) beyond[p] += kp.coefficient;
    }
  for (std::size_t p = 0; p < out.size(); ++p) out[p].beyond = mass[p] > 0 ? beyond[p] / mass[p] : 0;
  return out;
}

PredictorModel compileSingle(const Descriptor& d, const ScoreOptions& options, float searchRadius) {
  options.check();
  if (d.keypoints.empty()) throw Error("descriptor '" + d.pair + "' has no keypoints");
  PredictorModel m;
  m.pairs = {pairInfoOf(d)};
  assignSlots(m);
  m.searchRadius = searchRadius > 0 ? searchRadius : float(options.radiusScale) * largestDiagonal(m.pairs);
  const std::uint32_t per = std::max<std::uint32_t>(d.perOrientation, 1);
  for (std::size_t k = 0; k < d.keypoints.size(); ++k) {
    const Keypoint& kp = d.keypoints[k];
    m.centroids.push_back(kp.position);
    m.begin.push_back(std::uint32_t(m.kept.size()));
    addKeypoint(m, options, kp.provenance, kp.weight, std::min<std::uint32_t>(std::uint32_t(k / per), m.slots - 1));
  }
  m.begin.push_back(std::uint32_t(m.kept.size()));
  orderForScoring(m, float(options.singleOrderCell));
  return m;
}

void scoreTestPoint(const PredictorModel& m, const TestVectorSearch& search, const Vec3f& t, std::uint32_t self,
                    ScoreScratch& scratch, float* scores, float threshold, const float* slotThresholds) {
  const FlushSubnormals flush;  // the same on every thread, so the bits do not depend on which runs it
  const std::size_t n = m.centroids.size();
  const bool prune = threshold > 0 || slotThresholds;
  scratch.sums.assign(m.slots, 0.0);
  double* sums = scratch.sums.data();
  const double* allowed = nullptr;
  double* seen = nullptr;
  if (prune) {
    // A slot is abandoned once its deficit exceeds its normaliser less threshold times its divisor.
    // The 1e-6 keeps that decision safe from the rounding of the sums: an abandoned slot's score,
    // rounded to float, is below the threshold for certain. Slots that can never score (no weight,
    // or too little kept against the divisor) start abandoned.
    scratch.allowed.resize(m.slots);
    for (std::uint32_t s = 0; s < m.slots; ++s)
      scratch.allowed[s] =
          m.normaliser[s] > 0
              ? m.normaliser[s] - m.divisor[s] * double(slotThresholds ? slotThresholds[s] : threshold) * (1.0 - 1e-6)
              : -1.0;
    allowed = scratch.allowed.data();
    scratch.seen.assign(m.slots, 0.0);
    seen = scratch.seen.data();
    scratch.dead.resize(m.slots);
    for (std::uint32_t s = 0; s < m.slots; ++s) scratch.dead[s] = allowed[s] < 0;
  }
  // Deaths are noted as the scan meets them; once every slot is known dead, the rest is skipped.
  std::uint8_t* dead = scratch.dead.data();
  std::size_t living = prune ? std::size_t(std::count(scratch.dead.begin(), scratch.dead.end(), 0)) : 1;
  auto live = [&](std::size_t j) {
    for (std::uint32_t k = m.begin[j]; k < m.begin[j + 1]; ++k) {
      const std::uint32_t s = m.slot[k];
      if (dead[s]) continue;
      if (seen[s] - sums[s] <= allowed[s]) return true;
      dead[s] = 1;
      --living;
    }
    return false;
  };
  // In batches of up to kBatch centroids (or one larger centroid): the live ones are searched
  // together, their exponents written to one buffer (Exponents), one vectorised exp (Eigen's) taken over it,
  // and the sums added in keypoint order, so any thread count adds the same terms in the same order.
  // The buffer is aligned and padded to whole vectors so that every term takes Eigen's vector path:
  // a term's bits then do not depend on where in a batch it falls.
  constexpr std::uint32_t kBatch = 256, kBlock = 2048, kPad = 16;
  std::uint32_t start = self;
  for (std::size_t j = 0; j < n && living > 0;) {
    scratch.active.clear();
    scratch.offsets.clear();
    std::uint32_t count = 0;
    for (const std::size_t end = std::min(n, j + kBatch);
         j < end && (count == 0 || count + m.begin[j + 1] - m.begin[j] <= kBlock); ++j)
      if (!prune || live(j)) {
        scratch.active.push_back(std::uint32_t(j));
        scratch.offsets.push_back(m.centroids[j]);
        count += m.begin[j + 1] - m.begin[j];
      }
    const std::size_t batch = scratch.active.size();
    if (batch == 0) continue;
    scratch.terms.resize(std::max<std::size_t>(scratch.terms.size(), (count + kPad - 1) / kPad * kPad));
    scratch.kept.resize(std::max<std::size_t>(scratch.kept.size(), count));
    Exponents exponents(m, scratch.active.data(), t, prune ? dead : nullptr, scratch.kept.data(), scratch.terms.data());
    search.search(t, start, m.searchRadius, scratch.offsets.data(), batch, exponents);
    start = exponents.last;
    const std::uint32_t scored = exponents.scored, padded = (scored + kPad - 1) / kPad * kPad;
    float* terms = scratch.terms.data();
    const std::uint32_t* kept = scratch.kept.data();
    std::fill(terms + scored, terms + padded, 0.f);
    Eigen::Map<Eigen::ArrayXf, Eigen::AlignedMax> block(terms, Eigen::Index(padded));
    block = block.exp();
    for (std::uint32_t i = 0; i < scored; ++i) {
      const ScoringKeypoint& kp = m.kept[kept[i]];
      sums[kp.slot] += double(kp.coefficient * terms[i]);
      if (prune) seen[kp.slot] = kp.through;
    }
  }
  for (std::uint32_t s = 0; s < m.slots; ++s)
    scores[s] = prune && m.normaliser[s] - sums[s] > allowed[s] ? -1.f
                : m.normaliser[s] > 0                           ? float(std::min(1.0, sums[s] / m.divisor[s]))
                                                                : 0.f;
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

std::vector<std::uint32_t> spatialOrder(const std::vector<Vec3f>& points, const std::vector<std::uint32_t>& tests) {
  std::vector<Vec3f> at;
  at.reserve(tests.size());
  for (const std::uint32_t i : tests) at.push_back(points[i]);
  const std::vector<std::uint64_t> code = mortonCodes(at);
  std::vector<std::uint32_t> order(tests.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return code[a] < code[b]; });
  return order;
}

}  // namespace aff
