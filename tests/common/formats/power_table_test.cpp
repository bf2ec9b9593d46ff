// power.csv (facestudy/formats/power_table.h): the bytes written for a known table, a
// round trip that keeps a column name holding a comma whole, and a broken file refused
// with its file and line.
#include "facestudy/formats/power_table.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "facestudy/common/input_error.h"
#include "tests/temp_dir.h"

namespace facestudy::formats {
namespace {

PowerTable Table() {
  PowerTable t;
  t.columns = {"all_pairs", "ours, tuned_vs_base", "say \"hi\"_vs_base"};
  t.participants = {10, 20};
  t.power = {{0.05, 0.123456, 1.0}, {0.5, 0.99996, 0.0}};
  return t;
}

TEST(PowerTableTest, WritesFourDecimalsAndQuotesNamesThatNeedIt) {
  EXPECT_EQ(FormatPowerTable(Table()),
            "participants,all_pairs,\"ours, tuned_vs_base\",\"say \"\"hi\"\"_vs_base\"\n"
            "10,0.0500,0.1235,1.0000\n"
            "20,0.5000,1.0000,0.0000\n");
}

class PowerTableFileTest : public test::TempDir {};

TEST_F(PowerTableFileTest, ReadsBackWhatItWrote) {
  const PowerTable t = Table();
  WritePowerTable(t, dir_ / "power.csv");
  const PowerTable back = ReadPowerTable(dir_ / "power.csv");
  EXPECT_EQ(back.columns, t.columns);
  EXPECT_EQ(back.participants, t.participants);
  ASSERT_EQ(back.power.size(), 2u);
  EXPECT_EQ(back.power[0], (std::vector<double>{0.05, 0.1235, 1.0}));
  EXPECT_EQ(back.power[1], (std::vector<double>{0.5, 1.0, 0.0}));
}

std::string ErrorOf(const std::string& text) {
  try {
    ParsePowerTable(text, "power.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PowerTableTest, RefusesABrokenTable) {
  EXPECT_EQ(ErrorOf("n,anova\n10,0.5\n"), "power.csv:1: the first column is not participants");
  EXPECT_EQ(ErrorOf("participants,anova\n10,0.5\n20,1.5\n"),
            "power.csv:3: anova '1.5' is not from 0 to 1");
  EXPECT_NE(ErrorOf("participants,anova\n12x,0.5\n").find("power.csv:2: participants"),
            std::string::npos);
  EXPECT_NE(ErrorOf("participants,anova\n0,0.5\n").find("power.csv:2: participants"),
            std::string::npos);
}

TEST(PowerTableTest, ARowOfAnotherWidthIsAProgrammersError) {
  PowerTable t = Table();
  t.power[1].pop_back();
  EXPECT_THROW(FormatPowerTable(t), std::invalid_argument);
  t = Table();
  t.participants.push_back(30);
  EXPECT_THROW(FormatPowerTable(t), std::invalid_argument);
}

}  // namespace
}  // namespace facestudy::formats
