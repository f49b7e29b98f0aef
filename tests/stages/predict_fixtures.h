// Synthetic ground truth shared by the prediction tests: a cluttered floor, a descriptor of the
// space above a plane, and the plain reference scorer written straight from the formulas.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "pipeline/core/descriptor.h"
#include "stages/predict/predictor.h"

namespace aff::test {

// A floor (z = 0, a 5 mm grid over 1 x 1 m), a box-like bump and random clutter above it.
inline std::vector<Vec3f> clutteredScene(unsigned seed, std::size_t clutter) {
  std::vector<Vec3f> points;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j) points.emplace_back(0.005f * float(i), 0.005f * float(j), 0.f);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  for (std::size_t i = 0; i < clutter; ++i) points.emplace_back(u(rng), u(rng), 0.3f * u(rng));
  return points;
}

// Keypoints of the space above a plane: at height h, provenance straight down, some far away.
inline Descriptor planeDescriptor(const std::string& name, unsigned seed, int orientations, std::uint32_t n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.f, 1.f), h(0.02f, 0.12f);
  Descriptor d;
  d.pair = name;
  d.category = "Place";
  d.query = "thing";
  d.queryDiagonal = 0.6;
  d.orientations = orientations;
  d.perOrientation = n;
  std::vector<Keypoint> base;
  for (std::uint32_t i = 0; i < n; ++i) {
    const float height = h(rng);
    const float spread = i % 8 == 0 ? 0.8f : 0.15f;  // every eighth reaches beyond the search region
    base.push_back({Vec3f(spread * u(rng), spread * u(rng), height), Vec3f(0.001f * u(rng), 0.001f * u(rng), -height),
                    1.f - height / 0.12f});
  }
  for (int o = 0; o < orientations; ++o) {
    const Eigen::Matrix3f r = Eigen::AngleAxisf(float(2 * M_PI * o / orientations), Vec3f::UnitZ()).toRotationMatrix();
    for (const auto& k : base) d.keypoints.push_back({r * k.position, r * k.provenance, k.weight});
  }
  return d;
}

// The plain reference: brute-force nearest neighbours in the ball, the formulas in double, straight
// from the agglomerated descriptor's kept keypoints.
inline std::vector<double> referenceScores(const AgglomeratedDescriptor& d, const std::vector<Vec3f>& points,
                                           std::uint32_t self, float radius, ScoreKernel kernel, double minSigma) {
  const Vec3f t = points[self];
  std::vector<std::size_t> offset;
  std::size_t slots = 0;
  for (const auto& p : d.pairs) offset.push_back(slots), slots += std::size_t(p.orientations);
  std::vector<double> num(slots, 0.0), den(slots, 0.0);
  for (const auto& c : d.grid.centroids) {
    const Vec3f q = t + c.position;
    float best = INFINITY;
    std::size_t arg = 0;
    for (std::size_t j = 0; j < points.size(); ++j) {
      if (squaredDistance(points[j], t) > radius * radius) continue;
      const float dist = squaredDistance(points[j], q);
      if (dist < best) best = dist, arg = j;
    }
    const Eigen::Vector3d v = (points[arg] - q).cast<double>();
    for (std::uint32_t i = c.first; i < c.first + c.count; ++i) {
      const KeptKeypoint& k = d.grid.kept[i];
      const Eigen::Vector3d p = k.provenance.cast<double>();
      const double D = (v - p).norm() / p.norm(), w = k.weight;
      double a, sigma;
      if (kernel == ScoreKernel::Authors) {
        sigma = 0.4 * (1 + w);
        a = w;
      } else {
        sigma = std::max(w, minSigma);
        a = 1 / (std::sqrt(2 * M_PI) * sigma);
      }
      num[offset[k.pair] + k.orientation] += a * std::exp(-D * D / (2 * sigma * sigma));
      den[offset[k.pair] + k.orientation] += a;
    }
  }
  for (std::size_t s = 0; s < slots; ++s) num[s] = den[s] > 0 ? num[s] / den[s] : 0.0;
  return num;
}

}  // namespace aff::test
