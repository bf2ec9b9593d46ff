// The protocol's [exclusion] table: its rules read in the file's order with their lines,
// and each bad declaration refused at its line with what is wrong and what is allowed.
#include "runner/protocol/exclusion_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "facestudy/common/input_error.h"
#include "runner/protocol/protocol.h"
#include "tests/runner/temp_dir.h"

namespace facestudy {
namespace {

using ExclusionFile = test::TempDir;

// kProtocol has 11 lines; "\n[exclusion]\n" puts the table on line 13, its keys from 14.
std::string WithExclusion(const std::string& keys) {
  return std::string(test::kProtocol) + "\n[exclusion]\n" + keys;
}

TEST_F(ExclusionFile, RulesAreReadInTheFilesOrderWithTheirLines) {
  const protocol::Protocol p = protocol::ReadProtocol(
      Write("p.toml", WithExclusion("one_side_above = 0.9\nmedian_rt_below = 0.6\n"
                                    "focus_losses_above = 3\ndropped_refreshes_above = 0.2\n"
                                    "early_answers_above = 0.5\n")));
  const auto& r = p.analysis.exclusions;
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].name, "one_side_above");
  EXPECT_DOUBLE_EQ(r[0].bound, 0.9);
  EXPECT_EQ(r[0].line, 14);
  EXPECT_EQ(r[1].name, "median_rt_below");
  EXPECT_DOUBLE_EQ(r[1].bound, 0.6);
  EXPECT_EQ(r[1].line, 15);
  EXPECT_EQ(r[2].name, "focus_losses_above");
  EXPECT_DOUBLE_EQ(r[2].bound, 3);  // an integer is a number too
  EXPECT_EQ(r[4].name, "early_answers_above");
  EXPECT_EQ(r[4].line, 18);
  EXPECT_TRUE(protocol::ReadProtocol(Write("q.toml", test::kProtocol)).analysis.exclusions.empty());
  // With catch trials, their rule is taken (tests/runner/protocol/catch_reader_test.cpp).
  const protocol::Protocol c = protocol::ReadProtocol(
      Write("c.toml", WithExclusion("catch_correct_below = 0.8\n") + "\n[catch]\nper_block = 1\n"));
  ASSERT_EQ(c.analysis.exclusions.size(), 1u);
  EXPECT_EQ(c.analysis.exclusions[0].name, "catch_correct_below");
  EXPECT_EQ(c.analysis.exclusions[0].line, 14);
}

TEST_F(ExclusionFile, BadRulesAreRefusedAtTheirLine) {
  auto refusal = [&](const std::string& text) {
    return test::ProtocolRefusal(Write("p.toml", text));
  };
  const struct {
    std::string text;
    int line;
    const char* needle;
  } cases[] = {
      {WithExclusion("median_rt_below = 0.6\nfast = 0.3\n"), 15,
       "unknown rule 'fast'; the rules are catch_correct_below, median_rt_below, one_side_above, "
       "early_answers_above, focus_losses_above, dropped_refreshes_above"},
      {WithExclusion("one_side_above = 0.3\n"), 14,
       "one_side_above must lie between 0.5 and 1 (it is 0.3)"},
      {WithExclusion("median_rt_below = -1\n"), 14, "median_rt_below must be a positive number"},
      {WithExclusion("median_rt_below = nan\n"), 14, "(it is undefined)"},
      {WithExclusion("\nfocus_losses_above = -2\n"), 15, "a count of 0 or more"},
      {WithExclusion("early_answers_above = 1.01\n"), 14, "between 0 and 1"},
      {WithExclusion("median_rt_below = \"0.6\"\n"), 14,
       "median_rt_below must be a number, its bound (not text)"},
      {WithExclusion("one_side_above = true\n"), 14, "(not true or false)"},
      {WithExclusion("one_side_above = [0.9]\n"), 14, "(not a list)"},
      {WithExclusion("catch_correct_below = 0.8\n"), 14,
       "catch_correct_below needs catch trials: add a [catch] table"},
      {"exclusion = 3\n" + std::string(test::kProtocol), 1, "exclusion must be a table"},
  };
  for (const auto& c : cases) {
    const auto [line, why] = refusal(c.text);
    EXPECT_EQ(line, c.line) << why;
    EXPECT_NE(why.find(c.needle), std::string::npos) << why;
  }
}

}  // namespace
}  // namespace facestudy
