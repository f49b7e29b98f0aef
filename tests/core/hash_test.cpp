#include "pipeline/core/hash.h"

#include <gtest/gtest.h>

namespace aff {

TEST(Hasher, LengthPrefixedUpdatesDiffer) {
  EXPECT_NE(Hasher().text("ab").text("c").hex(), Hasher().text("a").text("bc").hex());
  EXPECT_EQ(Hasher().text("ab").hex(), Hasher().text("ab").hex());
  EXPECT_EQ(hashText("x").size(), 32u);
}

}  // namespace aff
