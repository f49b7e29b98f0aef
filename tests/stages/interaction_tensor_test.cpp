// Training on analytic shapes: provenance vectors end on the scene object, weights in [0, 1] and
// largest at the shortest vector, the weighted sampler prefers short vectors, orientations are exact
// rotations of the first, determinism, and the descriptor's binary round trip and errors.
#include "stages/train/interaction_tensor.h"

#include "pipeline/io/descriptor_io.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numeric>

#include <set>
#include "pipeline/core/error.h"
#include "pipeline/engine/config.h"
#include "pipeline/io/atomic_file.h"
#include "stages/assets/csg.h"
#include "tests/csg_util.h"
#include "tests/test_util.h"

namespace aff {
namespace {

struct Fixture {
  CsgNode slabShape = test::csgFromYaml("{box: {size: [0.6, 0.6, 0.1], center: [0, 0, 0.05]}}");   // top at z = 0.1
  CsgNode ballShape = test::csgFromYaml("{sphere: {radius: 0.05, center: [0.02, -0.01, 0.16]}}");  // 1 cm above
  Mesh slab = meshCsg(slabShape, 0.002), ball = meshCsg(ballShape, 0.002);
  TrainOptions options;
  Fixture() {
    options.querySamples = 4000;
    options.sceneSamples = 8000;
    options.keypoints = 256;
    options.seed = 5;
  }
};

TEST(InteractionTensor, ProvenanceWeightsAndReference) {
  Fixture f;
  const InteractionTensor it = computeInteractionTensor(f.ball, f.slab, f.options);
  ASSERT_GT(it.ibs.size(), 500u);
  EXPECT_NEAR(it.radius, std::sqrt(3.0) * 0.1, 2e-3);  // the ball's bounding-box diagonal
  std::size_t longest = 0, shortest = 0;
  for (std::size_t i = 0; i < it.ibs.size(); ++i) {
    // Every provenance vector ends on the scene object's surface (within the mesh's accuracy).
    const Vec3f tip = it.ibs[i] + it.provenance[i];
    EXPECT_LT(std::abs(f.slabShape.distance(tip.cast<double>())), 1e-3) << i;
    EXPECT_GE(it.weights[i], 0.0f);
    EXPECT_LE(it.weights[i], 1.0f);
    if (it.provenance[i].norm() > it.provenance[longest].norm()) longest = i;
    if (it.provenance[i].norm() < it.provenance[shortest].norm()) shortest = i;
  }
  EXPECT_FLOAT_EQ(it.weights[shortest], *std::max_element(it.weights.begin(), it.weights.end()));
  EXPECT_FLOAT_EQ(it.weights[longest], 0.0f);
  EXPECT_FLOAT_EQ(it.maxProvenance, it.provenance[longest].norm());
  // The IBS between a ball and a slab 1 cm below it: right under the ball it sits half-way, z = 0.105.
  std::vector<float> under;
  for (const auto& p : it.ibs)
    if (std::hypot(p.x() - 0.02f, p.y() + 0.01f) < 0.01f) under.push_back(p.z());
  ASSERT_GT(under.size(), 5u);
  std::sort(under.begin(), under.end());
  EXPECT_NEAR(under[under.size() / 2], 0.105f, 1e-3f);
  // Reference point: the slab sample closest to the ball, under the ball's lowest point.
  EXPECT_NEAR(it.reference.z(), 0.1f, 1e-3f);
  EXPECT_NEAR(it.reference.x(), 0.02f, 0.01f);
  EXPECT_NEAR(it.reference.y(), -0.01f, 0.01f);
}

TEST(InteractionTensor, WeightedSamplingPrefersShortVectors) {
  Fixture f;
  const InteractionTensor weighted = computeInteractionTensor(f.ball, f.slab, f.options);
  f.options.weightedSampling = false;
  const InteractionTensor uniform = computeInteractionTensor(f.ball, f.slab, f.options);
  auto meanLength = [](const InteractionTensor& it) {
    double sum = 0;
    for (auto i : it.selected) sum += it.provenance[i].norm();
    return sum / double(it.selected.size());
  };
  EXPECT_EQ(weighted.selected.size(), 256u);
  EXPECT_EQ(std::set<std::uint32_t>(weighted.selected.begin(), weighted.selected.end()).size(), 256u);  // distinct
  EXPECT_LT(meanLength(weighted), 0.8 * meanLength(uniform));
}

TEST(InteractionTensor, OrientationsAreExactRotationsOfTheFirst) {
  Fixture f;
  const InteractionTensor it = computeInteractionTensor(f.ball, f.slab, f.options);
  ASSERT_EQ(it.orientations, 8);
  const std::size_t n = it.selected.size();
  ASSERT_EQ(it.keypoints.size(), 8 * n);
  for (int k = 0; k < 8; ++k) {
    const Eigen::Matrix3f r = Eigen::AngleAxisf(float(2 * M_PI * k / 8), Vec3f::UnitZ()).toRotationMatrix();
    for (std::size_t i = 0; i < n; ++i) {
      const Keypoint& a = it.keypoints[i];
      const Keypoint& b = it.keypoints[std::size_t(k) * n + i];
      EXPECT_LT((r * a.position - b.position).norm(), 1e-6f);
      EXPECT_LT((r * a.provenance - b.provenance).norm(), 1e-6f);
      EXPECT_EQ(a.weight, b.weight);
      EXPECT_NEAR(b.position.z(), a.position.z(), 1e-6f);  // a rotation about +Z keeps heights
    }
  }
}

TEST(InteractionTensor, DeterministicAndDescriptorRoundTrip) {
  Fixture f;
  const InteractionTensor a = computeInteractionTensor(f.ball, f.slab, f.options);
  const InteractionTensor b = computeInteractionTensor(f.ball, f.slab, f.options);
  EXPECT_EQ(a.ibs, b.ibs);
  EXPECT_EQ(a.selected, b.selected);
  test::TempDir dir;
  Mat4d pose = Mat4d::Identity();
  pose(0, 3) = 0.25;
  pose(2, 3) = 0.75;
  const Descriptor d = descriptorOf(a, "Place-ball", "Place", "ball", pose);
  writeDescriptor(dir / "d.desc", d);
  const Descriptor back = readDescriptor(dir / "d.desc");
  EXPECT_EQ(back.pair, "Place-ball");
  EXPECT_EQ(back.category, "Place");
  EXPECT_EQ(back.query, "ball");
  EXPECT_EQ(back.trainingPose, pose);
  EXPECT_EQ(back.queryDiagonal, a.queryDiagonal);
  EXPECT_GT(back.queryDiagonal, 0.0);
  EXPECT_EQ(back.reference, d.reference);
  EXPECT_EQ(back.orientations, 8);
  EXPECT_EQ(back.perOrientation, 256u);
  ASSERT_EQ(back.keypoints.size(), d.keypoints.size());
  for (std::size_t i = 0; i < d.keypoints.size(); ++i) {
    EXPECT_EQ(back.keypoints[i].position, d.keypoints[i].position);
    EXPECT_EQ(back.keypoints[i].provenance, d.keypoints[i].provenance);
    EXPECT_EQ(back.keypoints[i].weight, d.keypoints[i].weight);
  }
  // Damaged files: tests/io/descriptor_io_test.cpp.
}

TEST(InteractionTensor, DegenerateInputIsAClearError) {
  Fixture f;
  Mesh far = f.ball;
  for (auto& p : far.positions) p += Vec3f(5, 0, 0);
  try {
    computeInteractionTensor(far, f.slab, f.options);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("too far apart"), std::string::npos) << e.what();
  }
  EXPECT_THROW(computeInteractionTensor(Mesh{}, f.slab, f.options), Error);
}

}  // namespace
}  // namespace aff

namespace aff {
namespace {

TEST(InteractionTensor, OptionsOutsideTheStageRangesAreRefusedByName) {
  Fixture f;
  TrainOptions o = f.options;
  o.keypoints = 0;
  try {
    computeInteractionTensor(f.ball, f.slab, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "train options: keypoints: 0 is out of range (allowed: an integer >= 1 and <= 100000)");
  }
  o = f.options;
  o.radiusScale = -1;
  EXPECT_THROW(o.check(), Error);
  EXPECT_NO_THROW(TrainOptions{}.check());
}

}  // namespace
}  // namespace aff

namespace aff {
namespace {

// A floor pair: a ball resting 1 mm above the floor that a box beside it (5 cm away) stands on.
TEST(InteractionTensor, AFloorPairTrainsAgainstTheFloorUnderTheQuery) {
  const Mesh box = meshCsg(test::csgFromYaml("{box: {size: [0.2, 0.2, 0.3], center: [0, 0, 0.15]}}"), 0.002);
  const Mesh ball = meshCsg(test::csgFromYaml("{sphere: {radius: 0.05, center: [0.2, 0, 0.051]}}"), 0.002);
  TrainOptions o = Fixture().options;
  // IBS points right under the ball, below 1 cm: only the floor can put them there.
  auto underTheBall = [](const InteractionTensor& it) {
    std::size_t n = 0;
    for (const auto& p : it.ibs)
      if (std::hypot(p.x() - 0.2f, p.y()) < 0.02f && p.z() < 0.01f) ++n;
    return n;
  };
  const InteractionTensor without = computeInteractionTensor(ball, box, o);
  const InteractionTensor with = computeInteractionTensor(ball, box, o, nullptr, nullptr, true);
  EXPECT_EQ(without.floorSamples, 0u);
  EXPECT_EQ(without.floorKeypoints, 0u);
  EXPECT_EQ(underTheBall(without), 0u);
  EXPECT_GT(with.floorSamples, 100u);
  EXPECT_GT(underTheBall(with), 5u);
  // The keypoints counted as the floor's end on it (z = 0 beyond the box's footprint); the weights
  // favour them, the ball being nearer the floor than the box.
  std::size_t onFloor = 0;
  for (const auto i : with.selected) {
    const Vec3f tip = with.ibs[i] + with.provenance[i];
    if (std::abs(tip.z()) < 1e-6f && tip.x() > 0.1f + 1e-3f) ++onFloor;
  }
  EXPECT_EQ(onFloor, with.floorKeypoints);
  EXPECT_GT(with.floorKeypoints, with.selected.size() / 4);
  // The reference point stays on the box (its side facing the ball), not under the ball on the floor.
  for (const auto* it : {&without, &with}) {
    EXPECT_NEAR(it->reference.x(), 0.1f, 2e-3f);
    EXPECT_GT(it->reference.z(), 0.01f);
  }
  // options.floor = false trains as the paper: the same IBS as without the pair's floor.
  o.floor = false;
  const InteractionTensor off = computeInteractionTensor(ball, box, o, nullptr, nullptr, true);
  EXPECT_EQ(off.ibs, without.ibs);
  EXPECT_EQ(off.selected, without.selected);
  // A query that does not rest on the floor is refused, by name.
  o.floor = true;
  Mesh raised = ball;
  for (auto& p : raised.positions) p.z() += 0.1f;
  try {
    computeInteractionTensor(raised, box, o, nullptr, nullptr, true);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("floor: the query's lowest point is 0.10", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace aff
