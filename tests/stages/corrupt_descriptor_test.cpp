// A property of the descriptor path, over every float of a descriptor's keypoints: replaced by NaN,
// an infinity, 1e30, -1e30 or -1, the file is either rejected by its reader with a message, or it
// is scored, on every exact backend, to scores in [0, 1] (or abandoned), and scoring finishes (a NaN
// or overflowing search once looped forever; ctest's timeout would catch a hang).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "pipeline/io/atomic_file.h"
#include "pipeline/io/descriptor_io.h"
#include "stages/predict/predictor.h"
#include "stages/predict/test_vectors.h"
#include "tests/stages/predict_fixtures.h"
#include "tests/test_util.h"

namespace aff {
namespace {

TEST(CorruptDescriptor, EveryKeypointFloatReplacedIsRejectedOrScoredSafely) {
  test::TempDir dir;
  const Descriptor good = test::planeDescriptor("Place-a", 4, 2, 12);
  writeDescriptor(dir / "good.desc", good);
  const std::string bytes = readFile(dir / "good.desc");
  const std::size_t keypointBytes = good.keypoints.size() * 7 * sizeof(float);
  ASSERT_GT(bytes.size(), keypointBytes);
  const std::size_t first = bytes.size() - keypointBytes;  // the keypoints close the file
  const std::vector<Vec3f> points = test::clutteredScene(3, 100);
  const std::vector<std::unique_ptr<TestVectorSearch>> searches = [&] {
    std::vector<std::unique_ptr<TestVectorSearch>> s;
    for (auto b : {SearchBackend::Delaunay, SearchBackend::Embree, SearchBackend::BruteForce})
      s.push_back(makeTestVectorSearch(b, points));
    return s;
  }();
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), 1e30f, -1e30f,
                       -1.f};
  std::size_t rejected = 0, scored = 0;
  for (std::size_t at = first; at + 4 <= bytes.size(); at += 4)
    for (float value : bad) {
      std::string damaged = bytes;
      std::memcpy(&damaged[at], &value, 4);
      test::writeText(dir / "bad.desc", damaged);
      Descriptor d;
      try {
        d = readDescriptor(dir / "bad.desc");
      } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind((dir / "bad.desc").string() + ": keypoint ", 0), 0u) << e.what();
        ++rejected;
        continue;
      }
      ++scored;
      const PredictorModel m = compileSingle(d, ScoreOptions{}, 0.3f);
      std::vector<float> scores(m.slots);
      ScoreScratch scratch;
      for (const auto& search : searches)
        for (std::uint32_t self : {5u, 20100u}) {
          scoreTestPoint(m, *search, points[self], self, scratch, scores.data());
          for (float s : scores) EXPECT_TRUE(s == -1.f || (s >= 0.f && s <= 1.f)) << "score " << s << " at byte " << at;
        }
    }
  // Every NaN, infinity and 1e30 is refused; -1 passes where it is a coordinate (fine) and is refused
  // as a weight.
  EXPECT_EQ(rejected + scored, 5 * keypointBytes / 4);
  EXPECT_EQ(scored, good.keypoints.size() * 6);
}

}  // namespace
}  // namespace aff
