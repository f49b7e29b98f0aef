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
// `group` (0, 1, 2, ... per index), counts[g - 1] of them come from the indices of group g and the
// rest from group 0.
std::vector<std::uint32_t> chooseKeypoints(const std::vector<float>& weights, std::size_t n, bool weighted,
                                           std::uint64_t seed, const std::vector<char>* group = nullptr,
                                           const std::vector<std::size_t>& counts = {}) {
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
  if (!group) {
    best(keys, n, chosen);
  } else {
    std::vector<std::vector<std::pair<double, std::uint32_t>>> byGroup(counts.size() + 1);
    for (const auto& k : keys) byGroup[std::size_t((*group)[k.second])].push_back(k);
    std::size_t taken = 0;
    for (std::size_t g = 1; g < byGroup.size(); ++g) {
      best(byGroup[g], counts[g - 1], chosen);
      taken += counts[g - 1];
    }
    best(byGroup[0], n - std::min(n, taken), chosen);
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

// Points on a vertical tube round (axis x, y) from `bottom` up to `top`, as many per square metre
// as the query's own samples.
std::vector<Vec3f> tubeSamples(const Vec3d& axis, double radius, double top, double bottom, const Mesh& query,
                               std::size_t querySamples, std::uint64_t seed) {
  const double queryArea = measure(query).area;
  const double area = 2 * M_PI * radius * (top - bottom);
  const auto n = std::size_t(std::llround(double(querySamples) * area / std::max(queryArea, 1e-12)));
  std::mt19937_64 rng(seed);
  std::vector<Vec3f> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double z = bottom + (top - bottom) * unit(rng), a = 2 * M_PI * unit(rng);
    out.push_back(Vec3d(axis.x() + radius * std::cos(a), axis.y() + radius * std::sin(a), z).cast<float>());
  }
  return out;
}

// The water stream of a Fill pair: a tube from its top down to the query's top; none where the
// query reaches higher (a bucket: it comes nearer the outlet than the stream would).
std::vector<Vec3f> streamSamples(const PairFocus& f, const Aabb& queryBox, const Mesh& query, std::size_t querySamples,
                                 std::uint64_t seed) {
  const double top = f.streamTop.z(), bottom = queryBox.max.z();
  if (!(top > bottom)) return {};
  return tubeSamples(f.streamTop, f.streamRadius, top, bottom, query, querySamples, seed);
}

// A floor pair's floor (Sit: the feet rest on it): a horizontal square at the scene object's lowest
// point, under the query's footprint and a tenth of its diagonal round it, sampled as densely as the
// scene object (at most 4 times its samples). Only the part the query reaches matters: further out
// the IBS is far from the query, its weights small.
std::vector<Vec3f> floorSamples(const Aabb& queryBox, double diagonal, const Mesh& scene, const Mesh& near,
                                std::size_t sceneSamples, std::uint64_t seed) {
  const double floorZ = boundsOf(scene).min.z(), lowest = queryBox.min.z();
  if (lowest < floorZ - 0.002 || lowest > floorZ + 0.05)
    throw Error("floor: the query's lowest point is " + std::to_string(lowest - floorZ) +
                " m above the scene object's lowest point, the floor (allowed: -0.002 to 0.05; a floor pair's query "
                "rests on it)");
  const double margin = 0.1 * diagonal;
  const Vec3d lo(queryBox.min.x() - margin, queryBox.min.y() - margin, floorZ);
  const Vec3d hi(queryBox.max.x() + margin, queryBox.max.y() + margin, floorZ);
  const double area = (hi.x() - lo.x()) * (hi.y() - lo.y()), nearArea = measure(near).area;
  const auto n = std::size_t(std::llround(double(sceneSamples) * std::min(area / std::max(nearArea, 1e-12), 4.0)));
  std::mt19937_64 rng(seed);
  std::vector<Vec3f> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = lo.x() + (hi.x() - lo.x()) * unit(rng), y = lo.y() + (hi.y() - lo.y()) * unit(rng);
    out.push_back(Vec3d(x, y, floorZ).cast<float>());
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
  if (focus.probeRadius > 0) {
    const auto probe =
        tubeSamples(focus.probeTop, focus.probeRadius, focus.probeTop.z(), focus.probeTop.z() - focus.probeLength,
                    query, querySamples, deriveSeed(o.seed, "probe"));
    it.probeStart = querySide.size();
    it.probeSamples = probe.size();
    querySide.insert(querySide.end(), probe.begin(), probe.end());
  }
}

// round(probe share x N) keypoints from the IBS points nearest the probe (of the query's side),
// round(share x N) from the other IBS points whose provenance vectors end in the focus sphere, the
// rest from the others.
std::vector<std::uint32_t> chooseFocusedKeypoints(const PairFocus& focus, const TrainOptions& o,
                                                  const std::vector<Vec3f>& querySide, InteractionTensor& it) {
  std::vector<char> group(it.ibs.size(), 0);
  const Vec3f c = focus.center.cast<float>();
  for (std::size_t i = 0; i < it.ibs.size(); ++i)
    if (double((it.ibs[i] + it.provenance[i] - c).norm()) <= focus.radius) group[i] = 1, ++it.focusPoints;
  const auto nFocus = std::size_t(std::llround(focus.share * double(o.keypoints)));
  std::vector<std::size_t> counts = {nFocus};
  if (it.probeSamples > 0) {
    const NearestNeighbourIndex side(querySide);
    for (std::size_t i = 0; i < it.ibs.size(); ++i) {
      if (side.nearest(it.ibs[i]).index < it.probeStart) continue;
      if (group[i] == 1) --it.focusPoints;  // the probe's share takes it
      group[i] = 2;
      ++it.probePoints;
    }
    counts.push_back(std::size_t(std::llround(focus.probeShare * double(o.keypoints))));
    if (it.probePoints < counts[1])
      throw Error("focus: probe: " + std::to_string(it.probePoints) + " IBS points lie nearest the probe, fewer than " +
                  "its share's " + std::to_string(counts[1]) + " keypoints");
  }
  if (it.focusPoints < nFocus)
    throw Error("focus: " + std::to_string(it.focusPoints) + " IBS points have provenance vectors ending within " +
                std::to_string(focus.radius) + " m of the focus centre, fewer than the share's " +
                std::to_string(nFocus) + " keypoints");
  auto chosen =
      chooseKeypoints(it.weights, o.keypoints, o.weightedSampling, deriveSeed(o.seed, "keypoints"), &group, counts);
  for (const auto i : chosen) {
    it.focusKeypoints += std::size_t(group[i] == 1);
    it.probeKeypoints += std::size_t(group[i] == 2);
  }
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
  o.bind("floor", &floor,
         "Honour the pairs' floor (Sit: the floor the feet rest on, sampled as part of the scene object; not in "
         "the paper); false: the scene object alone, as the paper.");
}

void TrainOptions::check() const { checkBoundOptions(*this, "train options"); }

InteractionTensor computeInteractionTensor(const Mesh& query, const Mesh& scene, const TrainOptions& o,
                                           const Vec3f* reference, const PairFocus* focus, bool floor) {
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
  // The reference point is on the scene object: the floor's samples come after its own.
  const std::size_t objectSamples = ss.positions.size();
  if (floor && o.floor) {
    const auto f = floorSamples(qbox, it.queryDiagonal, scene, near, o.sceneSamples, deriveSeed(o.seed, "floor"));
    it.floorSamples = f.size();
    ss.positions.insert(ss.positions.end(), f.begin(), f.end());
  }
  it.ibs = interactionBisectorSurface(querySide, ss.positions, ibsOptions);

  // Provenance vectors: from each IBS point to its nearest scene sample.
  const NearestNeighbourIndex sceneIndex(ss.positions);
  it.provenance.resize(it.ibs.size());
  std::vector<float> lengths(it.ibs.size());
  std::vector<char> onFloor(it.ibs.size(), 0);
  for (std::size_t i = 0; i < it.ibs.size(); ++i) {
    const auto hit = sceneIndex.nearest(it.ibs[i]);
    it.provenance[i] = ss.positions[hit.index] - it.ibs[i];
    lengths[i] = hit.distance;
    onFloor[i] = char(hit.index >= objectSamples);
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
    for (std::size_t i = 0; i < objectSamples; ++i) {
      const auto hit = queryIndex.nearest(ss.positions[i], best);
      if (hit.found && hit.distance < best) {
        best = hit.distance;
        it.reference = ss.positions[i];
      }
    }
  }

  it.selected = focus ? chooseFocusedKeypoints(*focus, o, querySide, it)
                      : chooseKeypoints(it.weights, o.keypoints, o.weightedSampling, deriveSeed(o.seed, "keypoints"));
  for (const auto i : it.selected) it.floorKeypoints += std::size_t(onFloor[i]);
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
