// The failsafe table (common/include/auv/common/failsafe.hpp) is the one description of every
// failsafe; docs/failsafes.md shows it. This keeps the two equal and the table well-formed.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "auv/common/failsafe.hpp"

using namespace auv;

TEST(Failsafe, TheDeadlineFollowsTheSamplePeriod) {
  EXPECT_DOUBLE_EQ(failsafe::deadline_s(0.5), 0.75);
  EXPECT_DOUBLE_EQ(failsafe::deadline_s(0.2), 0.3);
}

TEST(Failsafe, RulesAreInOrderOfPrecedenceWithOneCodeEach) {
  std::set<std::string> codes;
  int last = 0;
  for (const failsafe::Rule& r : failsafe::rules()) {
    EXPECT_GE(r.precedence, last) << r.code;
    last = r.precedence;
    EXPECT_TRUE(codes.insert(r.code).second) << "twice: " << r.code;
    EXPECT_GT(std::string(r.cause).size(), 10u) << r.code;
    EXPECT_GT(std::string(r.action).size(), 10u) << r.code;
    EXPECT_GT(std::string(r.clears).size(), 5u) << r.code;
  }
}

TEST(Failsafe, DocsFailsafesMdShowsTheTableOfTheCode) {
  const std::string path = std::string(AUV_SOURCE_DIR) + "/docs/failsafes.md";
  std::ifstream in(path);
  if (!in && !std::ifstream(std::string(AUV_SOURCE_DIR) + "/README.md"))
    GTEST_SKIP() << "this tree has no documentation (the tests' container leaves it out: .dockerignore)";
  ASSERT_TRUE(in) << "cannot read " << path;
  std::stringstream text;
  text << in.rdbuf();
  const std::string table = failsafe::markdown_table();
  EXPECT_NE(text.str().find(table), std::string::npos)
      << path << " does not hold the table of common/include/auv/common/failsafe.hpp; put this one in its place:\n"
      << table;
}
