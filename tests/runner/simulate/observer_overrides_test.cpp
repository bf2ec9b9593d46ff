// The observer model with the values given beside it: each one set replaces the model's
// (a file's or the built-in one), the others stay, and worths merge by condition.
#include "runner/simulate/observer_overrides.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "facestudy/common/input_error.h"
#include "tests/temp_dir.h"

namespace facestudy::simulate {
namespace {

namespace fs = std::filesystem;

// A model with every value apart from the defaults, so that a value taken from the wrong
// side shows.
ObserverModel Base() {
  ObserverModel m;
  m.intercept = -0.5, m.speed_slope = 0.25, m.lapse = 0.125, m.movies_slope = 0.75;
  m.worth = {{"ours", 0.5}, {"low", -0.25}};
  return m;
}

TEST(ObserverWithOverrides, NoneSetIsTheModel) {
  const ObserverModel m = ObserverWithOverrides(Base(), {});
  EXPECT_EQ(m.intercept, -0.5);
  EXPECT_EQ(m.speed_slope, 0.25);
  EXPECT_EQ(m.lapse, 0.125);
  EXPECT_EQ(m.movies_slope, 0.75);
  EXPECT_EQ(m.worth, Base().worth);
}

TEST(ObserverWithOverrides, EachOneSetReplacesTheModelsAndTheOthersStay) {
  ObserverOverrides o;
  o.speed_slope = -2.0;
  const ObserverModel a = ObserverWithOverrides(Base(), o);
  EXPECT_EQ(a.speed_slope, -2.0);
  EXPECT_EQ(a.intercept, -0.5);
  EXPECT_EQ(a.lapse, 0.125);
  o.intercept = 1.5, o.lapse = 0.0;  // a lapse of 0 is a value, not "not given"
  const ObserverModel b = ObserverWithOverrides(Base(), o);
  EXPECT_EQ(b.intercept, 1.5);
  EXPECT_EQ(b.speed_slope, -2.0);
  EXPECT_EQ(b.lapse, 0.0);
  EXPECT_EQ(b.movies_slope, 0.75);  // no override for it
}

TEST(ObserverWithOverrides, WorthsReplaceOrAddByCondition) {
  ObserverOverrides o;
  o.worth = {{"ours", 0.9}, {"new", 0.1}};
  const ObserverModel m = ObserverWithOverrides(Base(), o);
  EXPECT_EQ(m.worth, (std::map<std::string, double>{{"ours", 0.9}, {"low", -0.25}, {"new", 0.1}}));
}

// `--worth lipsync:ours=0.9` over an observer file's [worth.lipsync]: by question and
// condition, the file's other worths staying.
TEST(ObserverWithOverrides, QuestionWorthsReplaceOrAddByQuestionAndCondition) {
  ObserverModel base = Base();
  base.question_worth = {{"lipsync", {{"ours", 0.2}, {"low", -1.0}}}};
  ObserverOverrides o;
  o.question_worth = {{"lipsync", {{"ours", 0.9}}}, {"realism", {{"low", 0.5}}}};
  const ObserverModel m = ObserverWithOverrides(base, o);
  EXPECT_EQ(m.question_worth.at("lipsync"),
            (std::map<std::string, double>{{"ours", 0.9}, {"low", -1.0}}));
  EXPECT_EQ(m.question_worth.at("realism"), (std::map<std::string, double>{{"low", 0.5}}));
}

class ObserverModelOfTest : public test::TempDir {};

TEST_F(ObserverModelOfTest, NoFileIsTheBuiltInModelWithTheOverrides) {
  ObserverOverrides o;
  o.intercept = 0.75;
  const ObserverModel m = ObserverModelOf({}, o);
  const ObserverModel d;
  EXPECT_EQ(m.intercept, 0.75);
  EXPECT_EQ(m.speed_slope, d.speed_slope);
  EXPECT_EQ(m.lapse, d.lapse);
  EXPECT_TRUE(m.worth.empty());
}

TEST_F(ObserverModelOfTest, AFilesValuesGiveWayToTheOverridesOnly) {
  const fs::path file = Write("observer.toml",
                              "[preference]\nintercept = 0.2\nspeed_slope = -0.5\nlapse = 0.1\n"
                              "[worth]\nours = 0.7\nlow = -0.4\n");
  ObserverOverrides o;
  o.speed_slope = -0.3;
  o.worth = {{"low", 0.25}};
  const ObserverModel m = ObserverModelOf(file, o);
  EXPECT_EQ(m.intercept, 0.2);     // the file's
  EXPECT_EQ(m.speed_slope, -0.3);  // given beside it
  EXPECT_EQ(m.lapse, 0.1);         // the file's
  EXPECT_EQ(m.worth, (std::map<std::string, double>{{"ours", 0.7}, {"low", 0.25}}));
  EXPECT_EQ(m.rt_mu, ObserverModel().rt_mu);  // neither names it: the default
  EXPECT_THROW(ObserverModelOf(dir_ / "missing.toml", o), InputError);
}

}  // namespace
}  // namespace facestudy::simulate
