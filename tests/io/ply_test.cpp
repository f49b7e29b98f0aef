// The PLY reader on hand-made files in ScanNet's exact layout (bytes built here, not by our writer),
// ASCII files, other property sets read by name, and every class of malformed input.
#include "pipeline/io/ply.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "pipeline/core/error.h"
#include "tests/test_util.h"

namespace aff {
namespace {

using test::appendLE;

const char* kScanNetHeader =
    "ply\n"
    "format binary_little_endian 1.0\n"
    "comment VCGLIB generated\n"
    "element vertex 4\n"
    "property float x\n"
    "property float y\n"
    "property float z\n"
    "property uchar red\n"
    "property uchar green\n"
    "property uchar blue\n"
    "property uchar alpha\n"
    "element face 2\n"
    "property list uchar int vertex_indices\n"
    "end_header\n";

// A unit square in the z = 0.5 plane, two triangles, four colours.
std::string scanNetBody() {
  std::string b;
  const float xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i) {
    appendLE<float>(b, xy[i][0]);
    appendLE<float>(b, xy[i][1]);
    appendLE<float>(b, 0.5f);
    for (std::uint8_t c : {std::uint8_t(10 * i), std::uint8_t(20 * i), std::uint8_t(30 * i), std::uint8_t(255)})
      appendLE<std::uint8_t>(b, c);
  }
  for (const auto& f : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
    appendLE<std::uint8_t>(b, 3);
    for (int v : f) appendLE<std::int32_t>(b, v);
  }
  return b;
}

std::string errorOf(const std::string& bytes) {
  try {
    parsePly(bytes, "scene.ply");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Ply, ReadsScanNetBinaryLayout) {
  const Mesh m = parsePly(kScanNetHeader + scanNetBody(), "scene.ply");
  ASSERT_EQ(m.positions.size(), 4u);
  ASSERT_EQ(m.faces.size(), 2u);
  EXPECT_EQ(m.positions[2], Vec3f(1, 1, 0.5f));
  EXPECT_EQ(m.colors[3], (Rgba8{30, 60, 90, 255}));
  EXPECT_EQ(m.faces[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
  EXPECT_TRUE(m.normals.empty());
}

TEST(Ply, WriterReproducesScanNetBytesExactly) {
  const std::string original = kScanNetHeader + scanNetBody();
  EXPECT_EQ(encodePly(parsePly(original, "scene.ply")), original);
}

TEST(Ply, ReadsAsciiWithCrLfAndQuads) {
  const std::string text =
      "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nelement vertex 4\r\nproperty float x\r\n"
      "property float y\r\nproperty float z\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\n"
      "end_header\r\n0 0 0\r\n1 0 0\r\n1 1 0\r\n0 1 0\r\n4 0 1 2 3\r\n";
  const Mesh m = parsePly(text, "quad.ply");
  ASSERT_EQ(m.positions.size(), 4u);
  ASSERT_EQ(m.faces.size(), 2u);  // the quad becomes a fan of two triangles
  EXPECT_EQ(m.faces[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(m.faces[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
  EXPECT_FALSE(m.hasColors());
}

TEST(Ply, ReadsPropertiesByNameInAnyOrderAndType) {
  // Normals before positions, colours as floats, double z, an extra property and an extra element.
  std::string b;
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float nx\nproperty float ny\n"
      "property float nz\nproperty float quality\nproperty float red\nproperty float green\nproperty float blue\n"
      "property double z\nproperty float y\nproperty float x\nelement camera 1\nproperty list uchar float params\n"
      "element face 0\nproperty int flags\nproperty list uint uint vertex_index\nend_header\n";
  for (float v : {0.f, 0.f, 1.f, 7.f, 1.f, 0.5f, 0.f}) appendLE<float>(b, v);
  appendLE<double>(b, 3.0);
  appendLE<float>(b, 2.f);
  appendLE<float>(b, 1.f);
  appendLE<std::uint8_t>(b, 2);
  appendLE<float>(b, 9.f);
  appendLE<float>(b, 9.f);
  const Mesh m = parsePly(header + b, "extra.ply");
  ASSERT_EQ(m.positions.size(), 1u);
  EXPECT_EQ(m.positions[0], Vec3f(1, 2, 3));
  EXPECT_EQ(m.normals[0], Vec3f(0, 0, 1));
  EXPECT_EQ(m.colors[0], (Rgba8{255, 128, 0, 255}));
}

TEST(Ply, ReadsBigEndian) {
  std::string b;
  auto be = [&](float v) {
    char raw[4];
    std::memcpy(raw, &v, 4);
    for (int i = 3; i >= 0; --i) b.push_back(raw[i]);
  };
  be(1.5f), be(-2.f), be(4.f);
  const Mesh m = parsePly(
      "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n" +
          b,
      "be.ply");
  EXPECT_EQ(m.positions[0], Vec3f(1.5f, -2.f, 4.f));
}

TEST(Ply, RejectsTruncatedVertexData) {
  const std::string bytes = kScanNetHeader + scanNetBody().substr(0, 40);
  EXPECT_EQ(
      errorOf(bytes),
      "scene.ply: truncated: 4 vertices need 64 bytes but only 40 remain (vertex count does not match the file size)");
}

TEST(Ply, RejectsTruncatedFaces) {
  const std::string body = scanNetBody();
  EXPECT_EQ(errorOf(kScanNetHeader + body.substr(0, body.size() - 3)),
            "scene.ply: truncated: the file ends inside face 1 of 2");
}

TEST(Ply, RejectsTrailingBytes) {
  EXPECT_EQ(errorOf(kScanNetHeader + scanNetBody() + "xyz"),
            "scene.ply: 3 bytes after the last element (element counts do not match the file size)");
}

TEST(Ply, RejectsNonFiniteCoordinates) {
  std::string body = scanNetBody();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&body[16 + 4], &nan, 4);  // y of vertex 1
  EXPECT_EQ(errorOf(kScanNetHeader + body),
            "scene.ply: vertex 1 has a non-finite coordinate (1.000000, nan, 0.500000)");
}

TEST(Ply, RejectsFaceIndexOutOfRange) {
  std::string body = scanNetBody();
  const std::int32_t bad = 4;
  std::memcpy(&body[64 + 13 + 1 + 8], &bad, 4);  // third index of face 1
  EXPECT_EQ(errorOf(kScanNetHeader + body), "scene.ply: face 1 refers to vertex 4 but the file has 4 vertices");
  // A text index far beyond any integer type (the fuzzer's: converting it to one was undefined).
  const std::string ascii =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(errorOf(ascii + "3 0 1 555555555555555555555555555555555555555555\n"),
            "scene.ply: face 0 refers to vertex 5.55555555555556e+41 but the file has 3 vertices (the first face: does "
            "the header's vertex count, 3, match the vertex data?)");
}

// A header whose vertex count is one more than the data holds: the 5th "vertex" takes the first
// face's bytes, and the first face read is garbage. The message says where to look.
TEST(Ply, AVertexCountOffByOneIsNamed) {
  std::string header = kScanNetHeader;
  header.replace(header.find("element vertex 4"), 16, "element vertex 5");
  EXPECT_EQ(errorOf(header + scanNetBody()),
            "scene.ply: face 0 has 0 vertex indices (at least 3 needed) (the first face: does the header's vertex "
            "count, 5, match the vertex data?)");
}

TEST(Ply, RejectsUnsupportedFormatAndMalformedHeaders) {
  EXPECT_EQ(
      errorOf("ply\nformat binary_middle_endian 1.0\nend_header\n"),
      "scene.ply: unsupported format 'binary_middle_endian' (allowed: ascii, binary_little_endian, binary_big_endian)");
  EXPECT_EQ(errorOf("solid cube\nfacet normal 0 0 1\n"), "scene.ply: not a PLY file (it does not start with 'ply')");
  EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"),
            "scene.ply: header has no end_header line");
  EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n"),
            "scene.ply: header line 4: unsupported property type 'float128'");
  EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n"),
            "scene.ply: the vertex element has no 'z' property");
  EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n"),
            "scene.ply: the 'face' element comes before the 'vertex' element");
  EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement camera 0\nproperty float x\nend_header\n"),
            "scene.ply: no 'vertex' element");
}

TEST(Ply, RejectsBadAsciiValues) {
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_EQ(errorOf(head + "0 0 0\n1 abc 0\n3 0 1 1\n"),
            "scene.ply: line 11: expected a number for property 'y' of vertex 1, found 'abc'");
  EXPECT_EQ(errorOf(head + "0 0 0\n1 1 0\n2 0 1\n"),
            "scene.ply: face 0 has 2 vertex indices (at least 3 needed) (the first face: does the header's vertex "
            "count, 2, match the vertex data?)");
  EXPECT_EQ(errorOf(head + "0 0 0\n1 1 0\n3 0 1\n"), "scene.ply: truncated: the file ends inside face 0 of 1");
  EXPECT_EQ(errorOf(head + "0 0 0\n1 1 0\n3 0 1 1\n7\n"),
            "scene.ply: unexpected data after the last element at line 13 (element counts do not match the file)");
}

TEST(Ply, RejectsCountsAndIndicesThatCannotBeRight) {
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(errorOf(head + "3 nan 1 2\n"), "scene.ply: line 13: expected an integer for face 0 of 1, found 'nan'");
  EXPECT_EQ(errorOf(head + "3 0 1 inf\n"), "scene.ply: line 13: expected an integer for face 0 of 1, found 'inf'");
  EXPECT_EQ(errorOf(head + "-3 0 1 2\n"), "scene.ply: face 0 of 1 has a negative list length");
  EXPECT_EQ(errorOf(head + "200 0 1 2\n"), "scene.ply: truncated: the file ends inside face 0 of 1");
  // A tiny file that declares billions of vertices is rejected before anything is allocated.
  EXPECT_EQ(
      errorOf("ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
              "property float z\nend_header\n0 0 0\n"),
      "scene.ply: truncated: element 'vertex' declares 4000000000 entries but only 6 bytes remain (the count does "
      "not match the file size)");
  std::string bin =
      "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
      "property float z\nelement face 3000000000\nproperty list uchar int vertex_indices\nend_header\n";
  test::appendLE<std::uint8_t>(bin, 3);
  EXPECT_EQ(
      errorOf(bin),
      "scene.ply: truncated: element 'face' declares 3000000000 entries but only 1 bytes remain (the count does not "
      "match the file size)");
}

// Found by the PLY fuzzer: an element with no properties and a count of billions (it holds
// nothing) was skipped one empty entry at a time, for hours.
TEST(Ply, ElementsTheReaderSkipsAreCheckedAgainstTheFileSize) {
  const std::string vertices =
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  const Mesh m = parsePly("ply\nformat ascii 1.0\nelement extra 222222222227\n" + vertices, "scene.ply");
  EXPECT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[2], Vec3f(0, 1, 0));
  EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement extra 222222222227\nproperty list uchar int ids\n" + vertices),
            "scene.ply: truncated: element 'extra' declares 222222222227 entries but only 18 bytes remain (the count "
            "does not match the file size)");
}

TEST(Ply, FileRoundTripKeepsNormalsAndColours) {
  test::TempDir dir;
  Mesh m;
  m.positions = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 1, 0.25f)};
  m.normals = {Vec3f(0, 0, 1), Vec3f(0, 0, 1), Vec3f(0, 0, 1)};
  m.colors = {{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12}};
  m.faces = {{0, 1, 2}};
  for (PlyFormat f : {PlyFormat::BinaryLittleEndian, PlyFormat::BinaryBigEndian, PlyFormat::Ascii}) {
    writePly(dir / "m.ply", m, {f, ""});
    const Mesh r = readPly(dir / "m.ply");
    EXPECT_EQ(r.positions, m.positions);
    EXPECT_EQ(r.normals, m.normals);
    EXPECT_EQ(r.colors, m.colors);
    EXPECT_EQ(r.faces, m.faces);
  }
  EXPECT_THROW(readPly(dir / "missing.ply"), Error);
}

}  // namespace
}  // namespace aff
