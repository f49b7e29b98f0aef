// Helper programs: the exit status comes back (a signal as 128 + its number), the output lands in the
// log, arguments pass without a shell, and a program that does not exist is named in the error.
#include "pipeline/io/process.h"

#include <gtest/gtest.h>

#include "pipeline/io/atomic_file.h"
#include "tests/test_util.h"

namespace aff {
namespace {

TEST(Process, StatusAndLog) {
  test::TempDir dir;
  const auto log = dir / "log.txt";
  EXPECT_EQ(runProcess({"sh", "-c", "echo out; echo err >&2; exit 3"}, log), 3);
  EXPECT_EQ(readFile(log), "out\nerr\n");
  EXPECT_EQ(runProcess({"sh", "-c", "kill -TERM $$"}, log), 128 + 15);
  EXPECT_EQ(runProcess({"printf", "%s|", "a b", "it's"}, log), 0);
  EXPECT_EQ(tailOf(log, 1), "a b|it's|\n");
}

TEST(Process, MissingProgramIsNamed) {
  test::TempDir dir;
  try {
    runProcess({"/nonexistent/python3", "x.py"}, dir / "log.txt");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/python3: cannot run: No such file or directory");
  }
}

}  // namespace
}  // namespace aff
