// Atomic writes: a writer that fails midway leaves nothing under the final name, and an existing file
// is replaced only once the new one is complete.
#include "pipeline/io/atomic_file.h"

#include <gtest/gtest.h>

#include "pipeline/core/error.h"
#include "tests/test_util.h"

namespace aff {
namespace {

std::size_t entries(const std::filesystem::path& dir) {
  const std::filesystem::directory_iterator it(dir);
  return std::size_t(std::distance(begin(it), end(it)));
}

TEST(AtomicFile, InterruptedWriterLeavesNoFile) {
  test::TempDir dir;
  const auto path = dir / "out.bin";
  EXPECT_THROW(writeFileAtomic(path,
                               [](std::ostream& out) {
                                 out << std::string(100000, 'x');
                                 throw Error("interrupted");
                               }),
               Error);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(entries(dir.path()), 0u);  // the temporary is gone too
}

TEST(AtomicFile, OldContentSurvivesAFailedRewrite) {
  test::TempDir dir;
  const auto path = dir / "out.txt";
  writeFileAtomic(path, "old");
  {
    AtomicFile f(path);
    f.stream() << "new but unfinished";
    EXPECT_EQ(readFile(path), "old");  // not visible before commit
  }                                    // destroyed without commit, as when an exception unwinds
  EXPECT_EQ(readFile(path), "old");
  writeFileAtomic(path, "new");
  EXPECT_EQ(readFile(path), "new");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(AtomicFile, StaleTemporariesOfAKilledRunAreRecognisedAndRemoved) {
  test::TempDir dir;
  AtomicFile* leaked = new AtomicFile(dir / "scene.vdb");  // a killed process never runs the destructor
  leaked->stream() << "partial";
  leaked->stream().flush();
  const auto temp = leaked->tempPath();
  EXPECT_TRUE(isAtomicTempName(temp.filename().string()));
  EXPECT_FALSE(isAtomicTempName("scene.vdb"));
  test::writeText(dir / "keep.json", "{}");
  EXPECT_EQ(removeStaleTemporaries(dir.path()), 1);
  EXPECT_FALSE(std::filesystem::exists(temp));
  EXPECT_TRUE(std::filesystem::exists(dir / "keep.json"));
  delete leaked;
}

TEST(AtomicFile, ReportsUnwritableDestinations) {
  test::TempDir dir;
  test::writeText(dir / "file", "x");
  EXPECT_THROW(writeFileAtomic(dir / "file" / "below.txt", "y"), Error);
  try {
    readFile(dir / "missing.txt");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "missing.txt").string() + ": cannot open file: No such file or directory");
  }
}

}  // namespace
}  // namespace aff
