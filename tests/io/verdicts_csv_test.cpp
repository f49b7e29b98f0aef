// The oracle's tables as render.audit reads them: every column it uses, in file order, and errors
// that name the file and the line.
#include "pipeline/io/verdicts_csv.h"

#include <gtest/gtest.h>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"
#include "tests/test_util.h"

namespace aff {
namespace {

const std::string kHeader =
    "scene,test_point,pair,category,orientation,score,valid,reason,inside,deepest,near_field,support,above,bar,"
    "under,seat,outlet_sectors,lands_on\n";

TEST(VerdictsCsv, ReadsEveryRowInOrder) {
  test::TempDir dir;
  writeFileAtomic(dir / "o.csv", kHeader +
                                     "scene9000_00,12,Place-mug,Place,3,0.712000,1,valid,0,0.0000,0.900,40,0,0,0,0,0,"
                                     "table\n"
                                     "scene9000_00,13,Hang-cap,Hang,0,0.800000,0,behind_surface,2,0.0100,-1.000,0,0,"
                                     "3,0,0,0,\n");
  const std::vector<JudgedRow> rows = readVerdictsCsv(dir / "o.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].scene, "scene9000_00");
  EXPECT_EQ(rows[0].testPoint, 12u);
  EXPECT_EQ(rows[0].pair, "Place-mug");
  EXPECT_EQ(rows[0].category, "Place");
  EXPECT_EQ(rows[0].orientation, 3);
  EXPECT_DOUBLE_EQ(rows[0].score, 0.712);
  EXPECT_TRUE(rows[0].valid);
  EXPECT_EQ(rows[0].reason, "valid");
  EXPECT_EQ(rows[0].landsOn, "table");
  EXPECT_EQ(rows[0].measures,
            "inside 0 deepest 0.0000 near_field 0.900 support 40 above 0 bar 0 under 0 seat 0 outlet_sectors 0");
  EXPECT_FALSE(rows[1].valid);
  EXPECT_EQ(rows[1].reason, "behind_surface");
  EXPECT_EQ(rows[1].landsOn, "");
}

TEST(VerdictsCsv, BadTablesNameTheFileAndLine) {
  test::TempDir dir;
  const std::string f = (dir / "o.csv").string();
  auto errorOf = [&](const std::string& text) {
    writeFileAtomic(dir / "o.csv", text);
    try {
      readVerdictsCsv(dir / "o.csv");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(errorOf(""), f + ": empty (expected the oracle's header line)");
  EXPECT_EQ(errorOf("scene,test_point\n"), f + ": no column 'pair'");
  EXPECT_EQ(errorOf(kHeader + "scene9000_00,12,Place-mug\n"), f + ":2: 3 fields, the header has 18");
  EXPECT_EQ(errorOf(kHeader + "scene9000_00,x,Place-mug,Place,3,0.7,1,valid,0,0,0,0,0,0,0,0,0,\n"),
            f + ":2: a number column does not hold a number");
}

}  // namespace
}  // namespace aff
