// ScanNet folder discovery and `<scene>.txt` metadata.
#include "pipeline/io/scannet.h"

#include <gtest/gtest.h>

#include "pipeline/core/error.h"
#include "tests/test_util.h"

namespace aff {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseSceneMeta(text, "scene0000_00.txt");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ScanNetMeta, ParsesAxisAlignmentRowMajor) {
  const SceneMeta m = parseSceneMeta(
      "colorHeight = 968\naxisAlignment = 0 1 0 2 -1 0 0 3 0 0 1 4 0 0 0 1\nsceneType = Kitchen\n", "s.txt");
  ASSERT_TRUE(m.axisAlignment);
  EXPECT_EQ((*m.axisAlignment)(0, 1), 1.0);
  EXPECT_EQ((*m.axisAlignment)(1, 0), -1.0);
  EXPECT_EQ((*m.axisAlignment)(0, 3), 2.0);
  EXPECT_EQ((*m.axisAlignment)(2, 3), 4.0);
  EXPECT_EQ(m.sceneType, "Kitchen");
  EXPECT_EQ(m.values.at("colorHeight"), "968");
}

TEST(ScanNetMeta, MissingAxisAlignmentIsAllowed) {
  const SceneMeta m = parseSceneMeta("sceneType = Office\n", "s.txt");
  EXPECT_FALSE(m.axisAlignment);
}

TEST(ScanNetMeta, RejectsMalformedAxisAlignment) {
  EXPECT_EQ(errorOf("sceneType = x\naxisAlignment = 1 0 0\n"),
            "scene0000_00.txt:2: axisAlignment: expected 16 numbers (a row-major 4x4 matrix), found 3");
  EXPECT_EQ(errorOf("axisAlignment = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 nan\n"),
            "scene0000_00.txt:1: axisAlignment: 'nan' is not a finite number");
  EXPECT_EQ(errorOf("axisAlignment = 1 0 0 0 0 1 0 0 0 0 1 0 1 0 0 1\n"),
            "scene0000_00.txt:1: axisAlignment: the last row must be 0 0 0 1");
  const std::string identity = "axisAlignment = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n";
  EXPECT_EQ(errorOf(identity + "sceneType = x\n" + identity),
            "scene0000_00.txt:3: axisAlignment: given a second time (first on line 1); a scene has one alignment");
}

// Only rigid alignments: a singular matrix (it once read a scene as "1 stored points"), a scale, a
// shear or a mirror is named; ScanNet's own, printed to six decimals, pass.
TEST(ScanNetMeta, RejectsAlignmentsThatAreNotRigid) {
  EXPECT_EQ(errorOf("axisAlignment = 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1\n"),
            "scene0000_00.txt:1: axisAlignment: its 3x3 part is not a rotation (determinant 0, columns 0, 0 and 0 "
            "long): a scale, a shear, a mirror or a singular matrix would change the scene's shape");
  EXPECT_EQ(errorOf("axisAlignment = 1.5 0 0 0 0 1.5 0 0 0 0 1.5 0 0 0 0 1\n"),
            "scene0000_00.txt:1: axisAlignment: its 3x3 part is not a rotation (determinant 3.375, columns 1.5, 1.5 "
            "and 1.5 long): a scale, a shear, a mirror or a singular matrix would change the scene's shape");
  EXPECT_NE(errorOf("axisAlignment = 1 0.5 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n").find("is not a rotation (determinant 1,"),
            std::string::npos);
  EXPECT_NE(errorOf("axisAlignment = -1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n").find("is not a rotation (determinant -1,"),
            std::string::npos);
  // scene0000_00's alignment in ScanNet v2.
  EXPECT_TRUE(parseSceneMeta("axisAlignment = 0.945519 0.325568 0.000000 -5.384390 -0.325568 0.945519 0.000000 "
                             "-2.871780 0.000000 0.000000 1.000000 -0.064350 0.000000 0.000000 0.000000 1.000000\n",
                             "s.txt")
                  .axisAlignment);
}

// A byte-order mark before the first key (an editor saved it as "UTF-8 with BOM") is skipped: the
// alignment on the first line is read, not lost with a false "no axisAlignment" warning.
TEST(ScanNetMeta, AByteOrderMarkIsSkipped) {
  const SceneMeta m = parseSceneMeta(
      "\xEF\xBB\xBF"
      "axisAlignment = 1 0 0 2 0 1 0 0 0 0 1 0 0 0 0 1\nsceneType = Kitchen\n",
      "s.txt");
  ASSERT_TRUE(m.axisAlignment);
  EXPECT_EQ((*m.axisAlignment)(0, 3), 2.0);
}

TEST(ScanNetMeta, FormatRoundTrips) {
  SceneMeta m;
  Mat4d a = Mat4d::Identity();
  a(0, 3) = 1.0 / 3.0;
  a(1, 2) = -0.0;
  m.axisAlignment = a;
  m.values["sceneType"] = "bedroom";
  const std::string text = formatSceneMeta(m);
  EXPECT_EQ(text.find("-0 "), std::string::npos);
  const SceneMeta back = parseSceneMeta(text, "x.txt");
  EXPECT_EQ(*back.axisAlignment, a);
  EXPECT_EQ(back.sceneType, "bedroom");
}

TEST(ScanNetFolders, FindsScenesAndGlobs) {
  test::TempDir dir;
  for (const char* name : {"scene0002_00", "scene0000_01", "scene0000_00", "notes", "scene12"})
    std::filesystem::create_directories(dir / name);
  EXPECT_EQ(findScenes(dir.path(), {}), (std::vector<std::string>{"scene0000_00", "scene0000_01", "scene0002_00"}));
  EXPECT_EQ(findScenes(dir.path(), {"scene0000_*"}), (std::vector<std::string>{"scene0000_00", "scene0000_01"}));
  EXPECT_EQ(findScenes(dir.path(), {"scene0002_00", "scene9999_00"}),
            (std::vector<std::string>{"scene0002_00", "scene9999_00"}));
  try {
    findScenes(dir.path(), {"scene01*"});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), dir.path().string() + ": scene pattern 'scene01*' matches no scene folder");
  }
  EXPECT_THROW(findScenes(dir / "absent", {}), Error);
  // A symlink loop named like a scene is listed (it fails as that scene when read), not a stage error.
  std::filesystem::create_directory_symlink(dir / "scene0003_00", dir / "scene0003_00");
  EXPECT_EQ(findScenes(dir.path(), {}),
            (std::vector<std::string>{"scene0000_00", "scene0000_01", "scene0002_00", "scene0003_00"}));
  EXPECT_EQ(scanNetMeshPath("r/scene0000_00", "scene0000_00", ScanNetMesh::Clean2).string(),
            "r/scene0000_00/scene0000_00_vh_clean_2.ply");
  EXPECT_EQ(scanNetMeshPath("r/scene0000_00", "scene0000_00", ScanNetMesh::Clean).string(),
            "r/scene0000_00/scene0000_00_vh_clean.ply");
}

}  // namespace
}  // namespace aff
