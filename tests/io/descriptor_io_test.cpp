// The descriptor formats: every field survives a round trip, and a damaged file (a NaN, a weight out
// of [0, 1], counts that do not match the file, ranges that point nowhere, a wrong normaliser) is an
// error naming the file and the field, never a descriptor that scores wrongly.
#include "pipeline/io/descriptor_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"
#include "tests/test_util.h"

namespace aff {
namespace {

Descriptor sampleDescriptor() {
  Descriptor d;
  d.pair = "Hang-mug";
  d.category = "Hang";
  d.query = "mug";
  for (int k = 0; k < 16; ++k) d.trainingPose(k / 4, k % 4) = 0.25 * k - 1.0;
  d.queryDiagonal = 0.1734;
  d.reference = Vec3f(0.1f, -0.2f, 0.75f);
  d.orientations = 3;
  d.perOrientation = 4;
  for (int i = 0; i < 12; ++i)
    d.keypoints.push_back({Vec3f(0.01f * i, -0.02f * i, 0.5f), Vec3f(0.f, 0.001f * i, -0.03f), float(i) / 11.f});
  return d;
}

// Two pairs, three centroids holding five kept keypoints; normalisers are their slots' weight sums.
AgglomeratedDescriptor sampleAgglomerated() {
  AgglomeratedDescriptor d;
  d.key = "affordance_orientation";
  for (int p = 0; p < 2; ++p) {
    AgglomeratedPair pair;
    pair.name = p ? "Place-cup" : "Fill-glass";
    pair.category = p ? "Place" : "Fill";
    pair.query = p ? "cup" : "glass";
    pair.orientations = 2 + p;
    pair.reference = Vec3f(0.5f * p, 1.f, -0.25f);
    for (int k = 0; k < 16; ++k) pair.trainingPose(k / 4, k % 4) = k % 5 == 0 ? 1.0 : 0.01 * (k + p);
    pair.queryDiagonal = 0.2 + p;
    pair.normalisers.assign(std::size_t(pair.orientations), 0.0);
    pair.weights = p ? std::vector<float>{0.3f, 0.45f, 0.75f, 0.5f} : std::vector<float>{0.2f, 0.6f, 0.9f};
    d.pairs.push_back(pair);
  }
  d.grid.cellSize = 0.0075;
  d.grid.origin = Vec3f(-0.3f, -0.2f, -0.1f);
  d.grid.keypointsBefore = 40;
  const std::uint32_t counts[] = {2, 1, 2};
  std::uint32_t first = 0;
  for (int c = 0; c < 3; ++c) {
    d.grid.centroids.push_back({Vec3f(0.1f * c, 0.2f, -0.05f * c), first, counts[c]});
    first += counts[c];
  }
  const std::pair<std::uint32_t, std::uint16_t> owners[] = {{0, 1}, {1, 2}, {1, 0}, {0, 0}, {1, 2}};
  for (int k = 0; k < 5; ++k) {
    KeptKeypoint kk{owners[k].first, owners[k].second, Vec3f(0.01f * k, 0.f, 0.02f),
                    Vec3f(0.f, -0.01f, 0.003f * (k + 1)), 0.15f * float(k + 1)};
    d.grid.kept.push_back(kk);
    d.pairs[kk.pair].normalisers[kk.orientation] += kk.weight;
  }
  return d;
}

// `bytes` with the value at `offset` replaced.
template <class T>
std::string patched(std::string bytes, std::size_t offset, T value) {
  std::memcpy(bytes.data() + offset, &value, sizeof value);
  return bytes;
}

TEST(DescriptorIo, EveryFieldRoundTrips) {
  test::TempDir dir;
  const Descriptor d = sampleDescriptor();
  writeDescriptor(dir / "d.desc", d);
  const Descriptor back = readDescriptor(dir / "d.desc");
  EXPECT_EQ(back.pair, d.pair);
  EXPECT_EQ(back.category, d.category);
  EXPECT_EQ(back.query, d.query);
  EXPECT_EQ(back.trainingPose, d.trainingPose);
  EXPECT_EQ(back.queryDiagonal, d.queryDiagonal);
  EXPECT_EQ(back.reference, d.reference);
  EXPECT_EQ(back.orientations, d.orientations);
  EXPECT_EQ(back.perOrientation, d.perOrientation);
  ASSERT_EQ(back.keypoints.size(), d.keypoints.size());
  for (std::size_t i = 0; i < d.keypoints.size(); ++i) {
    EXPECT_EQ(back.keypoints[i].position, d.keypoints[i].position);
    EXPECT_EQ(back.keypoints[i].provenance, d.keypoints[i].provenance);
    EXPECT_EQ(back.keypoints[i].weight, d.keypoints[i].weight);
  }
  // Written again, the same bytes.
  writeDescriptor(dir / "again.desc", back);
  EXPECT_EQ(readFile(dir / "again.desc"), readFile(dir / "d.desc"));
}

TEST(DescriptorIo, DamagedDescriptorsAreClearErrors) {
  test::TempDir dir;
  writeDescriptor(dir / "d.desc", sampleDescriptor());
  const std::string bytes = readFile(dir / "d.desc");
  // Layout: magic 8, version 4, three names (4 + length each), pose 128, diagonal 8, reference 12,
  // orientations 4, per orientation 4, then 28 bytes per keypoint.
  const std::size_t names = 3 * 4 + std::string("Hang-mug").size() + std::string("Hang").size() + 3;
  const std::size_t pose = 12 + names, diagonal = pose + 128, counts = diagonal + 8 + 12, first = counts + 8;
  auto error = [&](const std::string& name, const std::string& content) {
    test::writeText(dir / name, content);
    return test::errorOf(readDescriptor, dir / name);
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(error("magic.desc", "NOTADESC" + bytes.substr(8)), ": not an affordance descriptor (wrong magic)");
  EXPECT_EQ(error("version.desc", patched(bytes, 8, std::uint32_t(9))),
            ": affordance descriptor version 9 is not supported (this build reads 2); retrain it");
  EXPECT_EQ(error("short.desc", bytes.substr(0, bytes.size() - 5)),
            ": descriptor holds 331 bytes of keypoints, expected 336");
  EXPECT_EQ(error("nan-weight.desc", patched(bytes, first + 5 * 28 + 24, nan)),
            ": keypoint 5 has weight nan (allowed: a number in [0, 1])");
  EXPECT_EQ(error("negative-weight.desc", patched(bytes, first + 24, -0.5f)),
            ": keypoint 0 has weight -0.500000 (allowed: a number in [0, 1])");
  EXPECT_EQ(error("nan-provenance.desc", patched(bytes, first + 2 * 28 + 16, nan)),
            ": keypoint 2 has a non-finite position or provenance vector");
  EXPECT_EQ(error("huge-position.desc", patched(bytes, first + 3 * 28 + 4, 1e30f)),
            ": keypoint 3 has a position or provenance vector beyond 1000 m of the reference point");
  EXPECT_EQ(error("pose.desc", patched(bytes, pose + 40, std::numeric_limits<double>::infinity())),
            ": pair Hang-mug has a non-finite training pose");
  EXPECT_EQ(error("diagonal.desc", patched(bytes, diagonal, 0.0)),
            ": pair Hang-mug has query diagonal 0.000000 (allowed: a finite number > 0)");
  EXPECT_EQ(error("orientations.desc", patched(bytes, counts, std::uint32_t(0))),
            ": pair Hang-mug has 0 orientations (allowed: 1 to 360)");
  // An orientation count that does not match the keypoints the file holds.
  EXPECT_EQ(error("count.desc", patched(bytes, counts, std::uint32_t(4))),
            ": descriptor holds 336 bytes of keypoints, expected 448");
  EXPECT_EQ(error("huge.desc", patched(bytes, counts + 4, std::uint32_t(0xffffffffu))),
            ": descriptor holds 336 bytes of keypoints, expected 360777252780");
}

TEST(DescriptorIo, AgglomeratedEveryFieldRoundTrips) {
  test::TempDir dir;
  const AgglomeratedDescriptor d = sampleAgglomerated();
  writeAgglomerated(dir / "a.bin", d);
  const AgglomeratedDescriptor back = readAgglomerated(dir / "a.bin");
  EXPECT_EQ(back.key, d.key);
  ASSERT_EQ(back.pairs.size(), d.pairs.size());
  for (std::size_t p = 0; p < d.pairs.size(); ++p) {
    EXPECT_EQ(back.pairs[p].name, d.pairs[p].name);
    EXPECT_EQ(back.pairs[p].category, d.pairs[p].category);
    EXPECT_EQ(back.pairs[p].query, d.pairs[p].query);
    EXPECT_EQ(back.pairs[p].orientations, d.pairs[p].orientations);
    EXPECT_EQ(back.pairs[p].reference, d.pairs[p].reference);
    EXPECT_EQ(back.pairs[p].trainingPose, d.pairs[p].trainingPose);
    EXPECT_EQ(back.pairs[p].queryDiagonal, d.pairs[p].queryDiagonal);
    EXPECT_EQ(back.pairs[p].normalisers, d.pairs[p].normalisers);
    EXPECT_EQ(back.pairs[p].weights, d.pairs[p].weights);
  }
  EXPECT_EQ(back.grid.cellSize, d.grid.cellSize);
  EXPECT_EQ(back.grid.origin, d.grid.origin);
  EXPECT_EQ(back.grid.keypointsBefore, d.grid.keypointsBefore);
  ASSERT_EQ(back.grid.centroids.size(), d.grid.centroids.size());
  for (std::size_t c = 0; c < d.grid.centroids.size(); ++c) {
    EXPECT_EQ(back.grid.centroids[c].position, d.grid.centroids[c].position);
    EXPECT_EQ(back.grid.centroids[c].first, d.grid.centroids[c].first);
    EXPECT_EQ(back.grid.centroids[c].count, d.grid.centroids[c].count);
  }
  ASSERT_EQ(back.grid.kept.size(), d.grid.kept.size());
  for (std::size_t k = 0; k < d.grid.kept.size(); ++k) {
    EXPECT_EQ(back.grid.kept[k].pair, d.grid.kept[k].pair);
    EXPECT_EQ(back.grid.kept[k].orientation, d.grid.kept[k].orientation);
    EXPECT_EQ(back.grid.kept[k].position, d.grid.kept[k].position);
    EXPECT_EQ(back.grid.kept[k].provenance, d.grid.kept[k].provenance);
    EXPECT_EQ(back.grid.kept[k].weight, d.grid.kept[k].weight);
  }
  writeAgglomerated(dir / "again.bin", back);
  EXPECT_EQ(readFile(dir / "again.bin"), readFile(dir / "a.bin"));
}

TEST(DescriptorIo, DamagedAgglomeratedDescriptorsAreClearErrors) {
  test::TempDir dir;
  const AgglomeratedDescriptor good = sampleAgglomerated();
  auto error = [&](const std::string& name, const AgglomeratedDescriptor& d) {
    writeAgglomerated(dir / name, d);
    return test::errorOf(readAgglomerated, dir / name);
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  AgglomeratedDescriptor d = good;
  d.grid.kept[3].weight = nan;
  EXPECT_EQ(error("nan.bin", d), ": kept keypoint 3 has weight nan (allowed: a number in [0, 1])");
  d = good;
  d.grid.kept[1].weight = 1.5f;
  EXPECT_EQ(error("weight.bin", d), ": kept keypoint 1 has weight 1.500000 (allowed: a number in [0, 1])");
  d = good;
  d.grid.kept[4].orientation = 3;  // Place-cup has 3 orientations: 0, 1, 2
  EXPECT_EQ(error("orientation.bin", d), ": kept keypoint 4 refers to pair 1, orientation 3, which is not listed");
  d = good;
  d.grid.kept[0].pair = 2;
  EXPECT_EQ(error("pair.bin", d), ": kept keypoint 0 refers to pair 2, orientation 1, which is not listed");
  d = good;
  d.pairs[0].normalisers[1] *= 2;
  EXPECT_EQ(error("normaliser.bin", d),
            ": pair 0 (Fill-glass) has normaliser 0.300000 in orientation 1, but its kept keypoints' weights sum to "
            "0.150000");
  d = good;
  d.pairs[1].normalisers[0] = -1;
  EXPECT_EQ(error("negative.bin", d), ": pair 1 (Place-cup) has normaliser -1.000000 (allowed: finite, >= 0)");
  d = good;
  d.pairs[1].weights = {0.9f};
  EXPECT_EQ(error("trained.bin", d),
            ": pair 1 (Place-cup) keeps 2 keypoints of weight 1.050000 in orientation 2, more than its 1 trained "
            "keypoints of weight 0.900000");
  d = good;
  d.pairs[0].weights[2] = 2.f;
  EXPECT_EQ(error("trained_weight.bin", d),
            ": pair 0 (Fill-glass) has trained weight 2.000000 (allowed: a number in [0, 1])");
  d = good;
  d.grid.centroids[1].first = 3;
  EXPECT_EQ(error("range.bin", d), ": centroid 1 holds keypoints 3 + 1 (expected 2 + at least 1)");
  d = good;
  d.grid.centroids[2].count = 3;
  EXPECT_EQ(error("tiling.bin", d), ": the centroids hold 6 keypoints, the file lists 5");
  d = good;
  d.grid.centroids[0].position.y() = std::numeric_limits<float>::infinity();
  EXPECT_EQ(error("centroid.bin", d), ": centroid 0 has a non-finite position");
  d = good;
  d.grid.centroids[1].position.x() = -1e30f;
  EXPECT_EQ(error("far-centroid.bin", d), ": centroid 1 lies beyond 1000 m of the reference point");
  d = good;
  d.grid.cellSize = 0;
  EXPECT_EQ(error("cell.bin", d), ": the cell size 0.000000 is not a finite number > 0");
  d = good;
  d.key = "pair";
  EXPECT_EQ(error("key.bin", d), ": the key 'pair' is not one of affordance, affordance_orientation");
  d = good;
  d.pairs[1].queryDiagonal = std::nan("");
  EXPECT_EQ(error("diagonal.bin", d), ": pair 1 (Place-cup) has query diagonal nan (allowed: a finite number > 0)");
  d = good;
  d.grid.keypointsBefore = 4;
  EXPECT_EQ(error("before.bin", d), ": the kept keypoints number 5, more than the 4 before agglomeration");

  // Counts that promise more than the file holds are refused before anything is allocated.
  writeAgglomerated(dir / "a.bin", good);
  const std::string bytes = readFile(dir / "a.bin");
  const std::size_t pairsAt = 8 + 4 + 4 + std::string("affordance_orientation").size() + 8 + 12 + 8;
  test::writeText(dir / "pairs.bin", patched(bytes, pairsAt, std::uint32_t(1u << 30)));
  EXPECT_EQ(test::errorOf(readAgglomerated, dir / "pairs.bin"),
            ": agglomerated descriptor says 1073741824 pairs of 176 bytes each but holds only " +
                std::to_string(bytes.size() - pairsAt - 4) + " more bytes");
  test::writeText(dir / "short.bin", bytes.substr(0, bytes.size() - 3));
  EXPECT_EQ(test::errorOf(readAgglomerated, dir / "short.bin"),
            ": agglomerated descriptor says 5 kept keypoints of 34 bytes each but holds only 167 more bytes");
  test::writeText(dir / "cut.bin", bytes.substr(0, 20));
  EXPECT_EQ(test::errorOf(readAgglomerated, dir / "cut.bin"), ": truncated agglomerated descriptor");
  test::writeText(dir / "magic.bin", "AFFDESC\n" + bytes.substr(8));
  EXPECT_EQ(test::errorOf(readAgglomerated, dir / "magic.bin"), ": not an agglomerated descriptor (wrong magic)");
  test::writeText(dir / "trailing.bin", bytes + "xy");
  EXPECT_EQ(test::errorOf(readAgglomerated, dir / "trailing.bin"), ": 2 unexpected trailing bytes");
}

TEST(DescriptorIo, AgglomeratedNamesRoundTrip) {
  EXPECT_EQ(agglomeratedName(0.01), "agglomerated_0.0100");
  EXPECT_EQ(agglomeratedName(0.0075), "agglomerated_0.0075");
  for (double e : {0.005, 0.0075, 0.01, 0.0005, 0.1}) EXPECT_EQ(cellSizeOfAgglomeratedName(agglomeratedName(e)), e);
  EXPECT_FALSE(cellSizeOfAgglomeratedName("agglomerated_").has_value());
  EXPECT_FALSE(cellSizeOfAgglomeratedName("agglomerated_0.01").has_value());  // not the writer's form
  EXPECT_FALSE(cellSizeOfAgglomeratedName("agglomerated_0.0100x").has_value());
  EXPECT_FALSE(cellSizeOfAgglomeratedName("Place-mug").has_value());
}

}  // namespace
}  // namespace aff
