#include "stages/train/interaction_tensor.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>

#include "pipeline/core/error.h"
#include "pipeline/core/hash.h"
#include "pipeline/core/mesh_measures.h"
#include "pipeline/spatial/nn_index.h"
#include "pipeline/spatial/surface_sampling.h"
#include "stages/train/ibs.h"

namespace aff {
namespace {

double unit(std::mt19937_64& rng) { return double(rng() >> 11) * (1.0 / 9007199254740992.0); }

// The scene faces that can hold samples within `radius` of `center`: only they matter for the IBS.
Mesh sceneNear(const Mesh& scene, const Vec3d& center, double radius) {
  Mesh near;
  near.positions = scene.positions;
  for (const auto& f : scene.faces) {
    Aabb box;
    for (auto v : f) box.extend(scene.positions[v].cast<double>());
    const Vec3d closest = center.cwiseMax(box.min).cwiseMin(box.max);
    if ((closest - center).norm() <= radius) near.faces.push_back(f);
  }
  return near;
}

// N distinct indices, with probability proportional to weight (Efraimidis-Spirakis keys u^(1/w)),
// or uniformly; ties in the keys are broken by index, so the choice depends on the seed only. With
// `inFocus`, `nFocus` of them come from the indices it marks and the rest from the others.
std::vector<std::uint32_t> chooseKeypoints(const std::vector<float>& weights, std::size_t n, bool weighted,
                                           std::uint64_t seed, const std::vector<char>* inFocus = nullptr,
                                           std::size_t nFocus = 0) {
  std::mt19937_64 rng(seed);
  std::vector<std::pair<double, std::uint32_t>> keys(weights.size());
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const double u = unit(rng);
    const double w = weighted ? double(weights[i]) : 1.0;
    // log(u) / w orders like u^(1/w); weight 0 points come last.
    keys[i] = {w > 0 ? std::log(std::max(u, 1e-300)) / w : -std::numeric_limits<double>::infinity(), std::uint32_t(i)};
  }
  const auto best = [](std::vector<std::pair<double, std::uint32_t>>& k, std::size_t m,
                       std::vector<std::uint32_t>& out) {
    m = std::min(m, k.size());
    std::partial_sort(k.begin(), k.begin() + std::ptrdiff_t(m), k.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    for (std::size_t i = 0; i < m; ++i) out.push_back(k[i].second);
  };
  std::vector<std::uint32_t> chosen;
  if (!inFocus) {
    best(keys, n, chosen);
  } else {
    std::vector<std::pair<double, std::uint32_t>> focusKeys, otherKeys;
    for (const auto& k : keys) ((*inFocus)[k.second] ? focusKeys : otherKeys).push_back(k);
    best(focusKeys, nFocus, chosen);
    best(otherKeys, n - std::min(n, nFocus), chosen);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

// The scene faces near `center` that `near` lacks.
Mesh facesBeyond(const Mesh& scene, const Mesh& near, const Vec3d& center, double radius) {
  Mesh extra = sceneNear(scene, center, radius);
  auto have = near.faces;
  std::sort(have.begin(), have.end());
  std::vector<std::array<std::uint32_t, 3>> kept;
  for (const auto& f : extra.faces)
    if (!std::binary_search(have.begin(), have.end(), f)) kept.push_back(f);
  extra.faces = std::move(kept);
  return extra;
}

// The water stream of a Fill pair: points on a vertical tube from its top down to the query's top,
// as many per square metre as the query's own samples; none where the query reaches higher (a
// bucket: it comes nearer the outlet than the stream would).
std::vector<Vec3f> streamSamples(const PairFocus& f, const Aabb& queryBox, const Mesh& query, std::size_t querySamples,
                                 std::uint64_t seed) {
  const double top = f.streamTop.z(), bottom = queryBox.max.z();
  if (!(top > bottom)) return {};
  const double queryArea = measure(query).area;
  const double area = 2 * M_PI * f.streamRadius * (top - bottom);
  const auto n = std::size_t(std::llround(double(querySamples) * area / std::max(queryArea, 1e-12)));
  std::mt19937_64 rng(seed);
  std::vector<Vec3f> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double z = bottom + (top - bottom) * unit(rng), a = 2 * M_PI * unit(rng);
    out.push_back(
        Vec3d(f.streamTop.x() + f.streamRadius * std::cos(a), f.streamTop.y() + f.streamRadius * std::sin(a), z)
            .cast<float>());
  }
  return out;
}

// A focus's additions to the IBS: the corridor, a sphere around the focus centre that reaches the
// query, so that the IBS between the query and the focus part is kept; the scene object there,
// sampled at near's density; and a Fill pair's water stream on the query's side.
void addFocus(const PairFocus& focus, const Mesh& query, const Aabb& queryBox, const Mesh& scene, const Mesh& near,
              const TrainOptions& o, std::vector<Vec3f>& querySide, SurfaceSamples& sceneSamples, IbsOptions& ibs,
              InteractionTensor& it) {
  if (sceneNear(scene, focus.center, focus.radius).faces.empty())
    throw Error("focus: no part of the scene object lies within " + std::to_string(focus.radius) +
                " m of the focus centre");
  const std::size_t querySamples = querySide.size();
  const NearestNeighbourIndex queryIndex(querySide);
  it.focusClip = std::max(focus.radius, double(queryIndex.nearest(focus.center.cast<float>()).distance));
  const Mesh extra = facesBeyond(scene, near, focus.center, 1.5 * it.focusClip);
  const double extraArea = measure(extra).area, nearArea = measure(near).area;
  if (extraArea > 0 && nearArea > 0) {
    const auto count = std::size_t(std::llround(double(o.sceneSamples) * std::min(extraArea / nearArea, 4.0)));
    if (count > 0) {
      const SurfaceSamples more = sampleSurface(extra, count, deriveSeed(o.seed, "scene-focus"));
      sceneSamples.positions.insert(sceneSamples.positions.end(), more.positions.begin(), more.positions.end());
    }
  }
  ibs.alsoCenter = focus.center;
  ibs.alsoRadius = it.focusClip;
  if (focus.streamRadius > 0) {
    const auto stream = streamSamples(focus, queryBox, query, querySamples, deriveSeed(o.seed, "stream"));
    it.streamSamples = stream.size();
    querySide.insert(querySide.end(), stream.begin(), stream.end());
  }
}

// round(share x N) keypoints from the IBS points whose provenance vectors end in the focus sphere,
// the rest from the others.
std::vector<std::uint32_t> chooseFocusedKeypoints(const PairFocus& focus, const TrainOptions& o,
                                                  InteractionTensor& it) {
  std::vector<char> inFocus(it.ibs.size(), 0);
  const Vec3f c = focus.center.cast<float>();
  for (std::size_t i = 0; i < it.ibs.size(); ++i)
    if (double((it.ibs[i] + it.provenance[i] - c).norm()) <= focus.radius) inFocus[i] = 1, ++it.focusPoints;
  const auto nFocus = std::size_t(std::llround(focus.share * double(o.keypoints)));
  if (it.focusPoints < nFocus)
    throw Error("focus: " + std::to_string(it.focusPoints) + " IBS points have provenance vectors ending within " +
                std::to_string(focus.radius) + " m of the focus centre, fewer than the share's " +
                std::to_string(nFocus) + " keypoints");
  auto chosen =
      chooseKeypoints(it.weights, o.keypoints, o.weightedSampling, deriveSeed(o.seed, "keypoints"), &inFocus, nFocus);
  for (const auto i : chosen) it.focusKeypoints += std::size_t(inFocus[i]);
  return chosen;
}

}  // namespace

void TrainOptions::declare(OptionTable& o) {
  o.bind("query_samples", &querySamples, "Surface samples on the query object (the authors use 100k).")
      .atLeast(100)
      .atMost(2000000);
  o.bind("scene_samples", &sceneSamples,
         "Surface samples on the scene object within 1.5 RAD of the query (the authors use 300k).")
      .atLeast(100)
      .atMost(5000000);
  o.bind("keypoints", &keypoints, "Keypoints N kept per orientation.").atLeast(1).atMost(100000);
  o.bind("orientations", &orientations, "Orientations about +Z through the reference point.").atLeast(1).atMost(360);
  o.bindChoice("sampling", &weightedSampling, {{"weighted", true}, {"uniform", false}},
               "Keypoint sampling: weighted (probability proportional to weight, favouring short provenance "
               "vectors, as the authors' code) or uniform.");
  o.bind("radius_scale", &radiusScale,
         "RAD, the clip radius around the query's centroid, as a multiple of its bounding-box diagonal.")
      .greaterThan(0)
      .atMost(4);
  o.bind("focus", &focus,
         "Honour the pairs' focus (the part of the scene object that makes Fill and Hang, with a share of the "
         "keypoints; not in the paper); false: train every pair as the paper does.");
}

void TrainOptions::check() const { checkBoundOptions(*this, "train options"); }

InteractionTensor computeInteractionTensor(const Mesh& query, const Mesh& scene, const TrainOptions& o,
                                           const Vec3f* reference, const PairFocus* focus) {
  o.check();
  if (query.faces.empty()) throw Error("the query object's mesh has no faces");
  if (scene.faces.empty()) throw Error("the scene object's mesh has no faces");
  InteractionTensor it;
  const Aabb qbox = boundsOf(query);
  it.queryDiagonal = qbox.size().norm();
  const SurfaceSamples qs = sampleSurface(query, o.querySamples, deriveSeed(o.seed, "query"));
  Vec3d centroid = Vec3d::Zero();
  for (const auto& p : qs.positions) centroid += p.cast<double>();
  centroid /= double(qs.positions.size());
  it.queryCentroid = centroid.cast<float>();
  it.radius = o.radiusScale * it.queryDiagonal;
  if (!(it.radius > 0)) throw Error("the query object is flat or empty (bounding-box diagonal 0)");
  const Mesh near = sceneNear(scene, centroid, it.radius * 1.5);
  if (near.faces.empty())
    throw Error("no part of the scene object lies within " + std::to_string(it.radius * 1.5) +
                " m of the query object; the objects are too far apart");
  SurfaceSamples ss = sampleSurface(near, o.sceneSamples, deriveSeed(o.seed, "scene"));

  IbsOptions ibsOptions;
  ibsOptions.center = centroid;
  ibsOptions.radius = it.radius;
  if (!o.focus) focus = nullptr;
  std::vector<Vec3f> querySide = qs.positions;  // the query's samples in the IBS, with the stream's
  if (focus) addFocus(*focus, query, qbox, scene, near, o, querySide, ss, ibsOptions, it);
  it.ibs = interactionBisectorSurface(querySide, ss.positions, ibsOptions);

  // Provenance vectors: from each IBS point to its nearest scene sample.
  const NearestNeighbourIndex sceneIndex(ss.positions);
  it.provenance.resize(it.ibs.size());
  std::vector<float> lengths(it.ibs.size());
  for (std::size_t i = 0; i < it.ibs.size(); ++i) {
    const auto hit = sceneIndex.nearest(it.ibs[i]);
    it.provenance[i] = ss.positions[hit.index] - it.ibs[i];
    lengths[i] = hit.distance;
  }
  it.minProvenance = *std::min_element(lengths.begin(), lengths.end());
  it.maxProvenance = *std::max_element(lengths.begin(), lengths.end());
  if (!(it.maxProvenance > 0)) throw Error("every IBS point lies on the scene object (coincident samples?)");
  it.weights.resize(lengths.size());
  for (std::size_t i = 0; i < lengths.size(); ++i) it.weights[i] = 1.0f - lengths[i] / it.maxProvenance;

  // Reference point: the scene sample closest to the query object, unless the pair sets one.
  if (reference) {
    it.reference = *reference;
  } else {
    const NearestNeighbourIndex queryIndex(qs.positions);
    float best = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < ss.positions.size(); ++i) {
      const auto hit = queryIndex.nearest(ss.positions[i], best);
      if (hit.found && hit.distance < best) {
        best = hit.distance;
        it.reference = ss.positions[i];
      }
    }
  }

  it.selected = focus ? chooseFocusedKeypoints(*focus, o, it)
                      : chooseKeypoints(it.weights, o.keypoints, o.weightedSampling, deriveSeed(o.seed, "keypoints"));
  it.orientations = o.orientations;
  it.keypoints.reserve(std::size_t(o.orientations) * it.selected.size());
  for (int k = 0; k < o.orientations; ++k) {
    const Eigen::Matrix3f r =
        Eigen::AngleAxisf(float(2.0 * M_PI * k / o.orientations), Vec3f::UnitZ()).toRotationMatrix();
    for (const auto i : it.selected)
      it.keypoints.push_back({r * (it.ibs[i] - it.reference), r * it.provenance[i], it.weights[i]});
  }
  return it;
}

Descriptor descriptorOf(const InteractionTensor& it, const std::string& pair, const std::string& category,
                        const std::string& query, const Mat4d& trainingPose) {
  Descriptor d;
  d.pair = pair;
  d.category = category;
  d.query = query;
  d.trainingPose = trainingPose;
  d.queryDiagonal = it.queryDiagonal;
  d.reference = it.reference;
  d.orientations = it.orientations;
  d.perOrientation = std::uint32_t(it.selected.size());
  d.keypoints = it.keypoints;
  return d;
}

}  // namespace aff
