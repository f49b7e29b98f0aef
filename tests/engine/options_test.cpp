// The option table: defaults, parsing of every type, constraints, resolved values and help text.
#include "pipeline/engine/options.h"

#include <gtest/gtest.h>

#include "pipeline/engine/config.h"
#include "pipeline/engine/progress.h"

namespace aff {
namespace {

struct Target {
  bool flag = false;
  std::int64_t n = 0;
  double x = 0;
  std::string s;
  std::vector<std::string> list;
  std::vector<double> sizes;
  OptionTable table;
  Target() {
    table.add("flag", &flag, true, "a flag");
    table.add("n", &n, 3, "a count").atLeast(1);
    table.add("x", &x, 0.5, "a fraction").atLeast(0).lessThan(1);
    table.add("s", &s, "b", "a choice").oneOf({"a", "b"});
    table.add("list", &list, {}, "names");
    table.add("sizes", &sizes, {0.005, 0.01}, "cell sizes").greaterThan(0).nonEmpty();
  }
  std::string apply(const std::string& yaml) {
    Diagnostics diag;
    table.apply(parseYaml(yaml, "o.yaml"), {"o.yaml", 1, 1}, "stage 't' (test)", diag);
    try {
      diag.throwIfAny();
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
};

TEST(Options, DefaultsApplyWhenAbsent) {
  Target t;
  EXPECT_EQ(t.apply("{}"), "");
  EXPECT_TRUE(t.flag);
  EXPECT_EQ(t.n, 3);
  EXPECT_EQ(t.s, "b");
  EXPECT_EQ(t.sizes, (std::vector<double>{0.005, 0.01}));
  EXPECT_FALSE(t.table.given("n"));
  EXPECT_EQ(t.table.resolvedJson(), R"({"flag":true,"list":[],"n":3,"s":"b","sizes":[0.005,0.01],"x":0.5})");
}

TEST(Options, ParsesEveryType) {
  Target t;
  EXPECT_EQ(t.apply("{flag: no, n: 7, x: 0.25, s: a, list: one, sizes: [1, 2]}"), "");
  EXPECT_FALSE(t.flag);
  EXPECT_EQ(t.n, 7);
  EXPECT_EQ(t.x, 0.25);
  EXPECT_EQ(t.s, "a");
  EXPECT_EQ(t.list, std::vector<std::string>{"one"});  // a scalar is a list of one
  EXPECT_EQ(t.sizes, (std::vector<double>{1, 2}));
  EXPECT_TRUE(t.table.given("n"));
  // A second apply starts again from the defaults.
  EXPECT_EQ(t.apply("{}"), "");
  EXPECT_EQ(t.n, 3);
}

TEST(Options, ConstraintMessages) {
  Target t;
  EXPECT_EQ(t.apply("{x: 1}"),
            "o.yaml:1:5: error: stage 't' (test): options.x: 1 is out of range (allowed: a number >= 0 and < 1)");
  EXPECT_EQ(t.apply("{sizes: [0.01, -1]}"),
            "o.yaml:1:9: error: stage 't' (test): options.sizes: -1 is out of range (allowed: a non-empty list of "
            "numbers, each > 0)");
  EXPECT_EQ(
      t.apply("{sizes: []}"),
      "o.yaml:1:9: error: stage 't' (test): options.sizes: an empty list is not allowed (allowed: a non-empty list "
      "of numbers, each > 0)");
  EXPECT_EQ(
      t.apply("{list: [a, [b]]}"),
      "o.yaml:1:8: error: stage 't' (test): options.list: item 1: [b] is a list, not a string (allowed: a list of "
      "strings)");
  EXPECT_EQ(
      t.apply("{n: 99999999999999999999}"),
      "o.yaml:1:5: error: stage 't' (test): options.n: '99999999999999999999' is too large (allowed: an integer >= 1)");
  EXPECT_EQ(t.apply("{x: .nan}"),
            "o.yaml:1:5: error: stage 't' (test): options.x: '.nan' is not a number (allowed: a number >= 0 and < 1)");
  EXPECT_EQ(
      t.apply("[1, 2]"),
      "o.yaml:1:1: error: stage 't' (test): options: [1, 2] is a list, not a map (allowed: a map of option names to "
      "values)");
}

TEST(Options, HelpTextListsEveryOption) {
  Target t;
  const std::string h = t.table.helpText();
  EXPECT_NE(h.find("  x (number, default 0.5)\n      a fraction\n      allowed: a number >= 0 and < 1\n"),
            std::string::npos)
      << h;
  EXPECT_NE(h.find("  s (string, default b)\n      a choice\n      allowed: one of: a, b\n"), std::string::npos) << h;
}

TEST(Progress, DescribesRateAndEta) {
  EXPECT_EQ(Progress::describe(10, 40, 5.0), "10/40 (25%), 2/s, ETA 15 s");
  EXPECT_EQ(Progress::describe(40, 40, 5.0), "40/40 (100%), 8/s");
  EXPECT_EQ(Progress::describe(7, 0, 2.0), "7, 3.5/s");
}

}  // namespace
}  // namespace aff
