// regularFileSize against every kind of path a reader may be given: it names each and never opens one.
#include "pipeline/core/regular_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "pipeline/core/error.h"
#include "tests/test_util.h"

namespace aff {
namespace {
namespace fs = std::filesystem;

std::string errorOf(const fs::path& p) {
  try {
    regularFileSize(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(RegularFile, SizeOfAFileAndWhatEverythingElseIs) {
  test::TempDir dir;
  test::writeText(dir / "a.ply", "12345");
  EXPECT_EQ(regularFileSize(dir / "a.ply"), 5u);
  fs::create_symlink("a.ply", dir / "link.ply");
  EXPECT_EQ(regularFileSize(dir / "link.ply"), 5u);
  fs::create_directories(dir / "folder.ply");
  EXPECT_EQ(errorOf(dir / "folder.ply"), (dir / "folder.ply").string() + ": is a folder, not a file");
  ASSERT_EQ(mkfifo((dir / "pipe.ply").c_str(), 0644), 0);
  EXPECT_EQ(errorOf(dir / "pipe.ply"), (dir / "pipe.ply").string() + ": is a FIFO (named pipe), not a regular file");
  fs::create_symlink("/dev/zero", dir / "zero.ply");
  EXPECT_EQ(errorOf(dir / "zero.ply"), (dir / "zero.ply").string() + ": is a device, not a regular file");
  fs::create_symlink("loop.ply", dir / "loop.ply");
  EXPECT_EQ(errorOf(dir / "loop.ply"),
            (dir / "loop.ply").string() + ": cannot be read: Too many levels of symbolic links");
  EXPECT_EQ(errorOf(dir / "none.ply"), (dir / "none.ply").string() + ": does not exist");
  fs::create_symlink("none.ply", dir / "dangling.ply");
  EXPECT_EQ(errorOf(dir / "dangling.ply"), (dir / "dangling.ply").string() + ": does not exist");
  const fs::path tooLong = dir / std::string(300, 'x');
  EXPECT_EQ(errorOf(tooLong), tooLong.string() + ": cannot be read: File name too long");
}

}  // namespace
}  // namespace aff
