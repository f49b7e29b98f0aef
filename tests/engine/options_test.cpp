// The option table: defaults, parsing of every type, constraints, resolved values and help text.
#include "pipeline/engine/options.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/core/error.h"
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
  std::string apply(const std::string& yaml);
};

// The error text of applying `yaml` to `table`, or empty.
std::string applied(OptionTable& table, const std::string& yaml) {
  Diagnostics diag;
  table.apply(parseYaml(yaml, "o.yaml"), {"o.yaml", 1, 1}, "stage 't' (test)", diag);
  try {
    diag.throwIfAny();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
std::string Target::apply(const std::string& yaml) { return applied(table, yaml); }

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

namespace aff {
namespace {

// An option struct as algorithms have them: the initialisers are the defaults, declare() binds the
// fields, check() tests hand-set values against the same constraints.
enum class Mode { Fast, Exact };
struct Algo {
  std::size_t samples = 500;  // the default, written once
  int turns = 8;
  double scale = 0.5;
  Mode mode = Mode::Exact;
  bool weighted = true;
  void declare(OptionTable& t) {
    t.bind("samples", &samples, "samples").atLeast(10).atMost(1000);
    t.bind("turns", &turns, "turns").atLeast(1).atMost(360);
    t.bind("scale", &scale, "scale").greaterThan(0);
    t.bindChoice("mode", &mode, {{"fast", Mode::Fast}, {"exact", Mode::Exact}}, "mode");
    t.bindChoice("sampling", &weighted, {{"weighted", true}, {"uniform", false}}, "sampling");
  }
  void check() const { checkBoundOptions(*this, "algo options"); }
};

TEST(Options, BoundStructsTakeTheirInitialisersAsDefaults) {
  Algo a;
  OptionTable table;
  a.declare(table);
  EXPECT_EQ(table.find("samples")->defaultText(), "500");
  EXPECT_EQ(table.find("turns")->defaultText(), "8");
  EXPECT_EQ(table.find("mode")->defaultText(), "exact");
  EXPECT_EQ(table.find("sampling")->allowed(), "one of: weighted, uniform");
  EXPECT_EQ(table.find("samples")->type(), OptionType::Int);
  a.samples = 7, a.mode = Mode::Fast, a.weighted = false;
  EXPECT_EQ(applied(table, "{}"), "");  // defaults again
  EXPECT_EQ(a.samples, 500u);
  EXPECT_EQ(a.mode, Mode::Exact);
  EXPECT_TRUE(a.weighted);
  EXPECT_EQ(applied(table, "{samples: 20, turns: 4, mode: fast, sampling: uniform}"), "");
  EXPECT_EQ(a.samples, 20u);
  EXPECT_EQ(a.turns, 4);
  EXPECT_EQ(a.mode, Mode::Fast);
  EXPECT_FALSE(a.weighted);
  EXPECT_EQ(table.resolvedJson(), R"({"mode":"fast","samples":20,"sampling":"uniform","scale":0.5,"turns":4})");
  EXPECT_EQ(applied(table, "{samples: -3}"),
            "o.yaml:1:11: error: stage 't' (test): options.samples: -3 is out of range (allowed: an integer >= 10 "
            "and <= 1000)");
  EXPECT_EQ(applied(table, "{turns: 99999999999}"),
            "o.yaml:1:9: error: stage 't' (test): options.turns: 99999999999 is out of range (allowed: an integer >= "
            "1 and <= 360)");
  EXPECT_EQ(applied(table, "{mode: exactly}"),
            "o.yaml:1:8: error: stage 't' (test): options.mode: 'exactly' is not allowed (allowed: one of: fast, "
            "exact); did you mean 'exact'?");
}

TEST(Options, CheckOfABoundStructNamesTheOptionTheValueAndWhatIsAllowed) {
  Algo a;
  EXPECT_NO_THROW(a.check());
  a.samples = 5;
  try {
    a.check();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "algo options: samples: 5 is out of range (allowed: an integer >= 10 and <= 1000)");
  }
  a = Algo{};
  a.scale = 0;
  try {
    a.check();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "algo options: scale: 0 is out of range (allowed: a number > 0)");
  }
  a.scale = std::nan("");
  EXPECT_THROW(a.check(), Error);
}

}  // namespace
}  // namespace aff
