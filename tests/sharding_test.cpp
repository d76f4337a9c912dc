// regress/sharding: every CI protocol's N shards run every case exactly once,
// and malformed or out-of-range variables are usage errors naming the variable.
#include "regress/sharding.h"

#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "regress/manifest.h"
#include "util/error.h"

namespace vkphong::regress {
namespace {

using Vars = std::map<std::string, std::string>;

Environment environment(const Vars& vars) {
  return [vars](const char* name) -> const char* {
    auto it = vars.find(name);
    return it == vars.end() ? nullptr : it->second.c_str();
  };
}

// The variables each protocol sets for shard `i` (0-based) of `n`.
struct Protocol {
  const char* name;
  std::optional<std::string> (*flag)(int i, int n);
  Vars (*vars)(int i, int n);
};
const Protocol kProtocols[] = {
    {"--shard", [](int i, int n) { return std::optional<std::string>(std::to_string(i) + "/" + std::to_string(n)); },
     [](int, int) { return Vars{}; }},
    {"Bazel", [](int, int) { return std::optional<std::string>(); },
     [](int i, int n) { return Vars{{"TEST_SHARD_INDEX", std::to_string(i)}, {"TEST_TOTAL_SHARDS", std::to_string(n)}}; }},
    {"GitLab", [](int, int) { return std::optional<std::string>(); },
     [](int i, int n) { return Vars{{"CI_NODE_INDEX", std::to_string(i + 1)}, {"CI_NODE_TOTAL", std::to_string(n)}}; }},
    {"CircleCI", [](int, int) { return std::optional<std::string>(); },
     [](int i, int n) {
       return Vars{{"CIRCLE_NODE_INDEX", std::to_string(i)}, {"CIRCLE_NODE_TOTAL", std::to_string(n)}};
     }},
};

TEST(Sharding, EveryProtocolsShardsRunEveryCaseExactlyOnce) {
  for (const Protocol& p : kProtocols)
    for (size_t cases : {0u, 1u, 2u, 7u, 33u})
      for (int n = 1; n <= 9; ++n) {
        std::vector<int> runs(cases, 0);
        for (int i = 0; i < n; ++i) {
          const Shard s = resolve_shard(p.flag(i, n), environment(p.vars(i, n)));
          ASSERT_EQ(s.index, i) << p.name;
          ASSERT_EQ(s.count, n) << p.name;
          for (size_t c : shard_cases(cases, s.index, s.count)) runs.at(c)++;
        }
        for (size_t c = 0; c < cases; ++c)
          EXPECT_EQ(runs[c], 1) << p.name << ": case " << c << " of " << cases << " in " << n << " shards";
      }
}

TEST(Sharding, DefaultIsOneShardAndHalfSetPairsAreIgnored) {
  const Shard none = resolve_shard(std::nullopt, environment({}));
  EXPECT_EQ(none.index, 0);
  EXPECT_EQ(none.count, 1);
  // GitLab sets CI_NODE_TOTAL=1 in every job, CI_NODE_INDEX only in parallel ones.
  const Shard gitlab = resolve_shard(std::nullopt, environment({{"CI_NODE_TOTAL", "1"}}));
  EXPECT_EQ(gitlab.count, 1);
  EXPECT_TRUE(gitlab.source.empty());
}

TEST(Sharding, FlagWinsThenBazelThenGitLabThenCircleCI) {
  const Vars all{{"TEST_SHARD_INDEX", "1"},  {"TEST_TOTAL_SHARDS", "2"},  {"CI_NODE_INDEX", "3"},
                 {"CI_NODE_TOTAL", "3"},     {"CIRCLE_NODE_INDEX", "3"}, {"CIRCLE_NODE_TOTAL", "4"}};
  EXPECT_EQ(resolve_shard(std::string("0/5"), environment(all)).count, 5);
  EXPECT_EQ(resolve_shard(std::nullopt, environment(all)).count, 2);
  Vars no_bazel = all;
  no_bazel.erase("TEST_SHARD_INDEX");
  const Shard gitlab = resolve_shard(std::nullopt, environment(no_bazel));
  EXPECT_EQ(gitlab.index, 2);  // CI_NODE_INDEX 3 of 3, 1-based
  EXPECT_EQ(gitlab.count, 3);
  no_bazel.erase("CI_NODE_INDEX");
  EXPECT_EQ(resolve_shard(std::nullopt, environment(no_bazel)).count, 4);
}

void expect_usage_error(const std::optional<std::string>& flag, const Vars& vars, const std::string& names) {
  try {
    resolve_shard(flag, environment(vars));
    ADD_FAILURE() << "accepted: " << names;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
    EXPECT_NE(std::string(e.what()).find(names), std::string::npos) << e.what();
  }
}

TEST(Sharding, BadValuesAreUsageErrorsNamingTheVariable) {
  expect_usage_error(std::nullopt, {{"CI_NODE_INDEX", "0"}, {"CI_NODE_TOTAL", "3"}}, "CI_NODE_INDEX");  // 1-based
  expect_usage_error(std::nullopt, {{"CI_NODE_INDEX", "4"}, {"CI_NODE_TOTAL", "3"}}, "CI_NODE_INDEX");
  expect_usage_error(std::nullopt, {{"TEST_SHARD_INDEX", "2"}, {"TEST_TOTAL_SHARDS", "2"}}, "TEST_SHARD_INDEX");
  expect_usage_error(std::nullopt, {{"CIRCLE_NODE_INDEX", "x"}, {"CIRCLE_NODE_TOTAL", "2"}}, "CIRCLE_NODE_INDEX");
  expect_usage_error(std::nullopt, {{"CIRCLE_NODE_INDEX", "0"}, {"CIRCLE_NODE_TOTAL", "0"}}, "CIRCLE_NODE_TOTAL");
  expect_usage_error(std::string("3/3"), {}, "--shard");
  expect_usage_error(std::string("1"), {}, "--shard");
}

}  // namespace
}  // namespace vkphong::regress
