// Atomic writes: a writer that fails midway leaves nothing under the final name, and an existing file
// is replaced only once the new one is complete.
#include "pipeline/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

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

TEST(AtomicFile, TemporariesOfDeadProcessesAreRemovedOthersKept) {
  test::TempDir dir;
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);  // now a pid of a process that no longer runs, as after a kill -9
  const std::string dead = ".scene.vdb.partial-" + std::to_string(child) + "-0";
  const std::string live = ".other.vdb.partial-1-0";  // pid 1 always runs: a parallel shard's file
  test::writeText(dir / dead, "partial");
  test::writeText(dir / live, "partial");
  test::writeText(dir / "keep.json", "{}");
  AtomicFile mine(dir / "mine.vdb");  // this process's own file in progress
  EXPECT_TRUE(isAtomicTempName(dead));
  EXPECT_TRUE(isAtomicTempName(mine.tempPath().filename().string()));
  EXPECT_FALSE(isAtomicTempName("scene.vdb"));
  EXPECT_EQ(removeStaleTemporaries(dir.path()), 1);
  EXPECT_FALSE(std::filesystem::exists(dir / dead));
  EXPECT_TRUE(std::filesystem::exists(dir / live));
  EXPECT_TRUE(std::filesystem::exists(mine.tempPath()));
  EXPECT_TRUE(std::filesystem::exists(dir / "keep.json"));
}

TEST(AtomicFile, StaleTemporariesBelowTheFolderAndScratchFoldersGoToo) {
  test::TempDir dir;
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  const std::string pid = std::to_string(child);
  test::writeText(dir / "scene0001_00" / (".mesh.ply.partial-" + pid + "-3"), "a 16 MB PLY, cut short");
  test::writeText(dir / "a" / "b" / (".x.csv.partial-" + pid + "-0"), "partial");
  test::writeText(dir / (".report.partial-" + pid) / "fig7.png", "a scratch folder's file");
  test::writeText(dir / ".report.partial-1" / "fig7.png", "a live process's scratch folder");
  test::writeText(dir / "scene0001_00" / "keep.ply", "ply");
  EXPECT_EQ(removeStaleTemporaries(dir.path()), 3);
  EXPECT_FALSE(std::filesystem::exists(dir / (".report.partial-" + pid)));
  EXPECT_FALSE(std::filesystem::exists(dir / "scene0001_00" / (".mesh.ply.partial-" + pid + "-3")));
  EXPECT_FALSE(std::filesystem::exists(dir / "a" / "b" / (".x.csv.partial-" + pid + "-0")));
  EXPECT_TRUE(std::filesystem::exists(dir / ".report.partial-1" / "fig7.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "scene0001_00" / "keep.ply"));
}

TEST(AtomicFile, ReportsUnwritableDestinations) {
  test::TempDir dir;
  test::writeText(dir / "file", "x");
  EXPECT_THROW(writeFileAtomic(dir / "file" / "below.txt", "y"), Error);
  try {
    readFile(dir / "missing.txt");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "missing.txt").string() + ": does not exist");
  }
}

}  // namespace
}  // namespace aff
