// Training with a pair's focus on an analytic case: a ball above a slab with a small block (the
// "tap") 28 cm over the ball, beyond the clip sphere. Without a focus no provenance vector ends on
// the block; with one, exactly round(share x N) keypoints do, each ending on it; the water stream
// adds IBS points between its top and the block (none where the query reaches higher); switching the focus off trains
// as the paper does, bit for bit; a focus on nothing, or one too small for its share, is an error that says so.
// And a ball on top of a bar: the probe under the bar gives its share of keypoints from the IBS there.
// And a probe in front of the block: it tells the block from a broad board as high.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>

#include "pipeline/core/error.h"
#include "stages/assets/csg.h"
#include "stages/train/interaction_tensor.h"
#include "tests/csg_util.h"

namespace aff {
namespace {

struct FocusFixture {
  // The slab's top at z = 0.1, the ball 1 cm above it (top at 0.21), the block's underside at 0.49.
  CsgNode sceneShape = test::csgFromYaml(
      "{union: [{box: {size: [0.6, 0.6, 0.1], center: [0, 0, 0.05]}}, "
      "{box: {size: [0.02, 0.02, 0.02], center: [0.02, -0.01, 0.5]}}]}");
  CsgNode blockShape = test::csgFromYaml("{box: {size: [0.02, 0.02, 0.02], center: [0.02, -0.01, 0.5]}}");
  CsgNode ballShape = test::csgFromYaml("{sphere: {radius: 0.05, center: [0.02, -0.01, 0.16]}}");
  Mesh scene = meshCsg(sceneShape, 0.002), ball = meshCsg(ballShape, 0.002);
  TrainOptions options;
  PairFocus focus;
  FocusFixture() {
    options.querySamples = 4000;
    options.sceneSamples = 8000;
    options.keypoints = 256;
    options.seed = 11;
    focus.center = Vec3d(0.02, -0.01, 0.5);
    focus.radius = 0.02;
    focus.share = 0.25;
  }
  bool onBlock(const InteractionTensor& it, std::size_t i) const {
    return std::abs(blockShape.distance((it.ibs[i] + it.provenance[i]).cast<double>())) < 1e-3;
  }
};

TEST(Focus, AShareOfTheKeypointsEndsOnTheFocusPart) {
  FocusFixture f;
  const InteractionTensor plain = computeInteractionTensor(f.ball, f.scene, f.options);
  for (std::size_t i = 0; i < plain.ibs.size(); ++i) ASSERT_FALSE(f.onBlock(plain, i)) << "beyond the clip sphere";
  EXPECT_EQ(plain.focusPoints, 0u);

  const InteractionTensor it = computeInteractionTensor(f.ball, f.scene, f.options, nullptr, &f.focus);
  EXPECT_GT(it.focusPoints, 64u);
  EXPECT_EQ(it.focusKeypoints, 64u);  // round(0.25 x 256)
  ASSERT_EQ(it.selected.size(), 256u);
  EXPECT_EQ(std::set<std::uint32_t>(it.selected.begin(), it.selected.end()).size(), 256u);
  std::size_t onBlock = 0;
  for (const auto i : it.selected) {
    const bool inSphere =
        double((it.ibs[i] + it.provenance[i] - f.focus.center.cast<float>()).norm()) <= f.focus.radius;
    if (inSphere) {
      EXPECT_TRUE(f.onBlock(it, i)) << i;
      // Between the ball's top (0.21) and the block's underside (0.49), or beside the block.
      EXPECT_GT(it.ibs[i].z(), 0.3f) << i;
    }
    onBlock += std::size_t(inSphere);
  }
  EXPECT_EQ(onBlock, 64u);
  // The corridor's clip sphere reaches from the block's centre to the ball.
  EXPECT_NEAR(it.focusClip, 0.5 - 0.21, 3e-3);
  // The reference point stays where the ball nearly touches the slab.
  EXPECT_NEAR(it.reference.z(), 0.1f, 1e-3f);
  // The other keypoints are drawn as before, from the rest: most still under the ball.
  std::size_t low = 0;
  for (const auto i : it.selected) low += std::size_t(it.ibs[i].z() < 0.2f);
  EXPECT_GT(low, 150u);
}

TEST(Focus, TheStreamReachesTowardsThePartAndOffTrainsAsThePaper) {
  FocusFixture f;
  PairFocus withStream = f.focus;
  withStream.streamTop = Vec3d(0.02, -0.01, 0.44);
  withStream.streamRadius = 0.005;
  const InteractionTensor it = computeInteractionTensor(f.ball, f.scene, f.options, nullptr, &withStream);
  // A tube of 5 mm radius and 23 cm from the ball's top, at the ball's density of samples.
  const double ballArea = 4 * M_PI * 0.05 * 0.05, tube = 2 * M_PI * 0.005 * (0.44 - 0.21);
  EXPECT_NEAR(double(it.streamSamples), 4000 * tube / ballArea, 0.05 * 4000 * tube / ballArea);
  // The IBS between the stream's top and the block: half-way, about z = 0.465, right above it.
  std::size_t between = 0;
  for (std::size_t i = 0; i < it.ibs.size(); ++i)
    if (std::hypot(it.ibs[i].x() - 0.02f, it.ibs[i].y() + 0.01f) < 0.004f && it.ibs[i].z() > 0.445f &&
        it.ibs[i].z() < 0.485f && f.onBlock(it, i)) {
      ++between;
      EXPECT_NEAR(it.ibs[i].z(), 0.465f, 0.01f);
    }
  EXPECT_GT(between, 0u);
  EXPECT_EQ(it.focusKeypoints, 64u);

  TrainOptions off = f.options;
  off.focus = false;
  const InteractionTensor paper = computeInteractionTensor(f.ball, f.scene, off, nullptr, &withStream);
  const InteractionTensor plain = computeInteractionTensor(f.ball, f.scene, f.options);
  EXPECT_EQ(paper.ibs, plain.ibs);
  EXPECT_EQ(paper.selected, plain.selected);
  EXPECT_EQ(paper.weights, plain.weights);
  EXPECT_EQ(paper.streamSamples, 0u);
}

TEST(Focus, AFocusOnNothingOrTooSmallForItsShareIsAnError) {
  FocusFixture f;
  auto errorOf = [&](const PairFocus& focus) -> std::string {
    try {
      computeInteractionTensor(f.ball, f.scene, f.options, nullptr, &focus);
    } catch (const Error& e) {
      return e.what();
    }
    return "(no error)";
  };
  PairFocus nowhere = f.focus;
  nowhere.center = Vec3d(0.02, -0.01, 0.7);
  EXPECT_EQ(errorOf(nowhere), "focus: no part of the scene object lies within 0.020000 m of the focus centre");
  PairFocus greedy = f.focus;
  greedy.share = 0.9;
  greedy.radius = 0.0105;  // only the block's underside and its middle
  const std::string message = errorOf(greedy);
  EXPECT_EQ(message.rfind("focus: ", 0), 0u) << message;
  EXPECT_NE(message.find("IBS points have provenance vectors ending within 0.010500 m of the focus centre, fewer "
                         "than the share's 230 keypoints"),
            std::string::npos)
      << message;
}

TEST(Focus, AStreamBelowTheQuerysTopAddsNothing) {
  FocusFixture f;
  PairFocus low = f.focus;
  low.streamTop = Vec3d(0.02, -0.01, 0.2);  // under the ball's top, 0.21
  low.streamRadius = 0.005;
  const InteractionTensor a = computeInteractionTensor(f.ball, f.scene, f.options, nullptr, &low);
  const InteractionTensor b = computeInteractionTensor(f.ball, f.scene, f.options, nullptr, &f.focus);
  EXPECT_EQ(a.streamSamples, 0u);
  EXPECT_EQ(a.ibs, b.ibs);
  EXPECT_EQ(a.selected, b.selected);
}

}  // namespace
}  // namespace aff

namespace aff {
namespace {

// A ball resting on top of a bar (Hang: a cap on a rail): the probe, the free space under the bar,
// gives its share of keypoints from the IBS under the bar, whose provenance vectors end on the bar.
TEST(Focus, TheProbeDrawsKeypointsFromTheFreeSpaceUnderTheBar) {
  const CsgNode barShape = test::csgFromYaml("{box: {size: [0.4, 0.025, 0.025], center: [0, 0, 0.5]}}");
  const Mesh bar = meshCsg(barShape, 0.002);  // its underside at z = 0.4875, its top at 0.5125
  const Mesh ball = meshCsg(test::csgFromYaml("{sphere: {radius: 0.05, center: [0, 0, 0.5635]}}"), 0.002);
  const TrainOptions options = FocusFixture().options;
  PairFocus focus;
  focus.center = Vec3d(0, 0, 0.5);
  focus.radius = 0.06;
  focus.share = 0.25;
  const InteractionTensor plain = computeInteractionTensor(ball, bar, options, nullptr, &focus);
  PairFocus probed = focus;
  probed.probeTop = Vec3d(0, 0, 0.4475);  // 4 cm under the bar
  probed.probeLength = 0.1;
  probed.probeRadius = 0.01;
  probed.probeShare = 0.2;
  const InteractionTensor it = computeInteractionTensor(ball, bar, options, nullptr, &probed);
  const double ballArea = 4 * M_PI * 0.05 * 0.05, tube = 2 * M_PI * 0.01 * 0.1;
  EXPECT_NEAR(double(it.probeSamples), 4000 * tube / ballArea, 0.05 * 4000 * tube / ballArea);
  EXPECT_EQ(it.probeKeypoints, 51u);  // round(0.2 x 256)
  EXPECT_EQ(it.focusKeypoints, 64u);
  ASSERT_EQ(it.selected.size(), 256u);
  auto under = [&](const InteractionTensor& t) {
    std::size_t n = 0;
    for (const auto i : t.selected) {
      if (t.ibs[i].z() >= 0.4875f) continue;
      ++n;
      // Under the bar, looking up at it.
      EXPECT_LT(std::abs(barShape.distance((t.ibs[i] + t.provenance[i]).cast<double>())), 1e-3) << i;
      EXPECT_GT(t.provenance[i].z(), 0.0f) << i;
    }
    return n;
  };
  EXPECT_GE(under(it), 51u);
  EXPECT_LT(under(plain), 10u);
  // The ball's reference point and its own keypoints stay: the same reference as without the probe.
  EXPECT_EQ(it.reference, plain.reference);

  PairFocus far = probed;
  far.probeTop = Vec3d(0, 0, -2);  // beyond the clip sphere: no IBS point is nearest it
  try {
    computeInteractionTensor(ball, bar, options, nullptr, &far);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "focus: probe: 0 IBS points lie nearest the probe, fewer than its share's 51 keypoints");
  }
}

}  // namespace
}  // namespace aff

namespace aff {
namespace {

// The score of the paper's Eq. 3 (the authors' kernel) at the training place itself: each keypoint's
// test vector to the nearest of `points` (brute force), against its provenance vector.
double scoreAtTrainingPlace(const InteractionTensor& it, const std::vector<Vec3f>& points) {
  double num = 0, den = 0;
  for (const auto i : it.selected) {
    float best = INFINITY;
    Vec3f nearest = Vec3f::Zero();
    for (const auto& q : points)
      if (const float d = (q - it.ibs[i]).squaredNorm(); d < best) best = d, nearest = q;
    const Eigen::Vector3d v = (nearest - it.ibs[i]).cast<double>(), p = it.provenance[i].cast<double>();
    const double D = (v - p).norm() / p.norm(), w = it.weights[i], sigma = 0.4 * (1 + w);
    num += w * std::exp(-D * D / (2 * sigma * sigma));
    den += w;
  }
  return num / den;
}

// Fill: the focus fixture's block is a tap's outlet over the ball. A broad board as high (a stool's
// seat over a bowl) looks the same to the focus's keypoints, which look up at its underside; a
// probe of the free space in front of the outlet, part of the query at training, adds keypoints
// that look across at the outlet and find the board just above them instead.
TEST(Focus, AProbeBesideTheOutletTellsATapFromABroadOverhang) {
  FocusFixture f;
  f.focus.streamTop = Vec3d(0.02, -0.01, 0.44);
  f.focus.streamRadius = 0.005;
  PairFocus probed = f.focus;
  probed.probeTop = Vec3d(0.02, 0.07, 0.47);  // 8 cm in front of the outlet, 2 cm under its underside
  probed.probeLength = 0.08;
  probed.probeRadius = 0.01;
  probed.probeShare = 0.3;
  const InteractionTensor plain = computeInteractionTensor(f.ball, f.scene, f.options, nullptr, &f.focus);
  const InteractionTensor it = computeInteractionTensor(f.ball, f.scene, f.options, nullptr, &probed);
  EXPECT_EQ(it.probeKeypoints, 77u);  // round(0.3 x 256)
  EXPECT_EQ(it.reference, plain.reference);

  const std::vector<Vec3f> tap = f.scene.positions;
  const std::vector<Vec3f> board =
      meshCsg(test::csgFromYaml("{union: [{box: {size: [0.6, 0.6, 0.1], center: [0, 0, 0.05]}}, "
                                "{box: {size: [0.36, 0.36, 0.02], center: [0.02, -0.01, 0.5]}}]}"),
              0.002)
          .positions;
  const double plainTap = scoreAtTrainingPlace(plain, tap), plainBoard = scoreAtTrainingPlace(plain, board);
  const double probedTap = scoreAtTrainingPlace(it, tap), probedBoard = scoreAtTrainingPlace(it, board);
  std::printf("focus only: tap %.3f, board %.3f; with the probe: tap %.3f, board %.3f\n", plainTap, plainBoard,
              probedTap, probedBoard);
  EXPECT_GT(plainTap, 0.9);
  EXPECT_GT(probedTap, 0.9);
  // Measured 0.97 / 0.90 and 0.98 / 0.76: the focus alone hardly tells them apart, the probe does.
  EXPECT_LT(plainTap - plainBoard, 0.1);
  EXPECT_GT(probedTap - probedBoard, 0.18);
  EXPECT_GT(probedTap - probedBoard, 2 * (plainTap - plainBoard));
}

}  // namespace
}  // namespace aff
