// One run per output folder: a second taker of a held lock is told who holds it (host, pid, start),
// the lock is free again once its holder is gone, and the holder's description goes with it.
#include "pipeline/engine/run_lock.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include "pipeline/io/atomic_file.h"
#include "tests/test_util.h"

namespace aff {
namespace {

TEST(RunLock, SecondTakerIsToldWhoHoldsIt) {
  test::TempDir dir;
  const auto path = dir / ".run.lock";
  std::string why;
  {
    auto first = RunLock::acquire(path, why);
    ASSERT_TRUE(first) << why;
    std::string busy;
    EXPECT_FALSE(RunLock::acquire(path, busy));
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    EXPECT_EQ(busy.rfind(dir.path().string() + " is in use by another run (host " + host + ", pid " +
                             std::to_string(::getpid()) + ", started ",
                         0),
              0u)
        << busy;
    EXPECT_NE(busy.find("; lock file " + path.string() +
                        "); wait for it to finish, or give this run another "
                        "run.output"),
              std::string::npos)
        << busy;
  }
  EXPECT_EQ(readFile(path), "");  // released: no holder described
  auto again = RunLock::acquire(path, why);
  EXPECT_TRUE(again) << why;
}

TEST(RunLock, UnopenableLockFileIsNamed) {
  std::string why;
  EXPECT_FALSE(RunLock::acquire("/nonexistent/folder/.run.lock", why));
  EXPECT_EQ(why, "/nonexistent/folder/.run.lock: cannot open the run's lock file: No such file or directory");
}

}  // namespace
}  // namespace aff
