// The predictions table: rows read back with every field, the file written again byte for byte, and
// a renamed or missing column, a short row or a bad number named with file, line and column.
#include "pipeline/io/predictions_csv.h"

#include <gtest/gtest.h>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"
#include "tests/test_util.h"

namespace aff {
namespace {

Prediction sample(int i) {
  Prediction p;
  p.scene = "scene9000_00";
  p.testPoint = std::uint64_t(i);
  p.pointIndex = std::uint32_t(1000 + 7 * i);
  p.position = Vec3d(1.25 + i, -0.5, 0.75);
  p.pair = i % 2 ? "Place-mug" : "Hang-coat-hanger";
  p.category = i % 2 ? "Place" : "Hang";
  p.orientation = i % 8;
  p.angle = 45.0 * (i % 8);
  p.score = 0.703125 + 0.001 * i;
  for (int k = 0; k < 16; ++k) p.pose(k / 4, k % 4) = k == 15 ? 1.0 : 0.125 * (k - 4) + 0.5 * i;
  return p;
}

std::string errorOf(const std::filesystem::path& path) { return test::errorOf(readPredictionsCsv, path); }

TEST(PredictionsCsv, RowsRoundTripWithEveryField) {
  test::TempDir dir;
  const std::vector<Prediction> rows = {sample(0), sample(1), sample(2)};
  writePredictionsCsv(dir / "a.csv", rows);
  const std::string text = readFile(dir / "a.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "scene,test_point,point_index,x,y,z,pair,category,orientation,angle,score,"
            "m00,m01,m02,m03,m10,m11,m12,m13,m20,m21,m22,m23,m30,m31,m32,m33");
  const std::string first = "scene9000_00,0,1000,1.250000,-0.500000,0.750000,Hang-coat-hanger,Hang,0,0.000,0.703125,";
  EXPECT_EQ(text.substr(text.find('\n') + 1, first.size()), first);
  const std::vector<Prediction> back = readPredictionsCsv(dir / "a.csv");
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(back[i].scene, rows[i].scene);
    EXPECT_EQ(back[i].testPoint, rows[i].testPoint);
    EXPECT_EQ(back[i].pointIndex, rows[i].pointIndex);
    EXPECT_EQ(back[i].position, rows[i].position);  // exact in 6 decimals
    EXPECT_EQ(back[i].pair, rows[i].pair);
    EXPECT_EQ(back[i].category, rows[i].category);
    EXPECT_EQ(back[i].orientation, rows[i].orientation);
    EXPECT_EQ(back[i].angle, rows[i].angle);
    EXPECT_NEAR(back[i].score, rows[i].score, 5e-7);
    EXPECT_LT((back[i].pose - rows[i].pose).cwiseAbs().maxCoeff(), 5e-7);
  }
  // What was read writes the same bytes, and columns may come in another order, with extras.
  writePredictionsCsv(dir / "b.csv", back);
  EXPECT_EQ(readFile(dir / "b.csv"), text);
  test::writeText(dir / "reordered.csv",
                  "note,score,scene,test_point,point_index,x,y,z,pair,category,orientation,angle,"
                  "m00,m01,m02,m03,m10,m11,m12,m13,m20,m21,m22,m23,m30,m31,m32,m33\n"
                  "hi,0.5,s,3,4,1,2,3,Place-cup,Place,2,90.000,"
                  "1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1\n");
  const auto reordered = readPredictionsCsv(dir / "reordered.csv");
  ASSERT_EQ(reordered.size(), 1u);
  EXPECT_EQ(reordered[0].score, 0.5);
  EXPECT_EQ(reordered[0].pair, "Place-cup");
  EXPECT_EQ(reordered[0].orientation, 2);
  EXPECT_EQ(reordered[0].pose, Mat4d::Identity());
  // A header alone is an empty table.
  test::writeText(dir / "empty.csv", predictionsCsvHeader());
  EXPECT_TRUE(readPredictionsCsv(dir / "empty.csv").empty());
}

TEST(PredictionsCsv, BadTablesNameFileLineAndColumn) {
  test::TempDir dir;
  writePredictionsCsv(dir / "a.csv", {sample(0), sample(1)});
  const std::string text = readFile(dir / "a.csv");
  const std::string header = text.substr(0, text.find('\n') + 1);
  const std::string row = text.substr(header.size(), text.find('\n', header.size()) + 1 - header.size());
  auto error = [&](const std::string& name, const std::string& content) {
    test::writeText(dir / name, content);
    return errorOf(dir / name);
  };
  std::string renamed = text;
  renamed.replace(renamed.find(",score,"), 7, ",scor,");
  EXPECT_EQ(error("renamed.csv", renamed).substr(0, 46), ": column 'score' is missing from the header (e");
  EXPECT_EQ(error("twice.csv", header.substr(0, header.size() - 1) + ",score\n"),
            ": column 'score' appears twice in the header");
  EXPECT_EQ(error("short.csv", header + row.substr(0, row.rfind(',')) + "\n"), ":2: 26 fields, the header has 27");
  std::string letters = row;
  letters.replace(letters.find("0.703125"), 8, "high");
  EXPECT_EQ(error("letters.csv", header + row + letters), ":3: column 'score': 'high' is not a finite number");
  std::string range = row;
  range.replace(range.find("0.703125"), 8, "1.500000");
  EXPECT_EQ(error("range.csv", header + range), ":2: column 'score': '1.500000' is not a score in [0, 1]");
  std::string negative = row;
  negative.replace(negative.find(",1000,"), 6, ",-3,");
  EXPECT_EQ(error("negative.csv", header + negative),
            ":2: column 'point_index': '-3' is not a whole number from 0 to 4294967295");
  std::string nan = row;
  nan.replace(nan.find("1.250000"), 8, "nan");
  EXPECT_EQ(error("nan.csv", header + nan), ":2: column 'x': 'nan' is not a finite number");
  EXPECT_EQ(error("none.csv", ""), ": empty file, expected the predictions header");
  EXPECT_EQ(errorOf(dir / "missing.csv"), ": cannot open the predictions table");
  // A name the table cannot carry is refused when written.
  Prediction p = sample(0);
  p.pair = "Place,mug";
  std::string out;
  EXPECT_THROW(appendPredictionRow(out, p), Error);
}

}  // namespace
}  // namespace aff
