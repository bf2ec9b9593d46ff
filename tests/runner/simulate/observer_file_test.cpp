// The observer TOML: written and read back to the same model, partial files keep the
// defaults, and every bad file named with its line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "facestudy/common/input_error.h"
#include "runner/simulate/observer_file.h"
#include "tests/temp_dir.h"

namespace facestudy::simulate {
namespace {

namespace fs = std::filesystem;

class ObserverFileTest : public test::TempDir {
 protected:
  fs::path Write(const std::string& text) {
    const fs::path p = dir_ / "observer.toml";
    std::ofstream(p) << text;
    return p;
  }
  // The message of reading `text`, or "" when it reads.
  std::string Error(const std::string& text) {
    try {
      ReadObserverModel(Write(text));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(ObserverFileTest, WrittenAndReadBackIsTheSameModel) {
  ObserverModel m;
  m.intercept = -0.25, m.duration_slope = 0.75, m.bias_sd = 0.5, m.lapse = 0.125;
  m.games_gap = -1.5, m.rt_tau = 0.625;
  m.worth = {{"ours", 0.5}, {"base line", -1.25}};
  WriteObserverModel(m, dir_ / "m.toml", "a comment\nover two lines");
  const ObserverModel r = ReadObserverModel(dir_ / "m.toml");
  EXPECT_EQ(r.intercept, m.intercept);
  EXPECT_EQ(r.duration_slope, m.duration_slope);
  EXPECT_EQ(r.bias_sd, m.bias_sd);
  EXPECT_EQ(r.lapse, m.lapse);
  EXPECT_EQ(r.games_gap, m.games_gap);
  EXPECT_EQ(r.rt_tau, m.rt_tau);
  EXPECT_EQ(r.worth, m.worth);
}

// A design of several questions: each question's own worths, in a [worth.QUESTION] table
// over [worth], read back as written and used for that question alone.
TEST_F(ObserverFileTest, EachQuestionHasItsOwnWorthTable) {
  ObserverModel m;
  m.worth = {{"ours", 0.25}};
  m.question_worth = {{"lipsync", {{"ours", 0.75}, {"baseline", -0.5}}},
                      {"realism", {{"ours", -1}}}};
  WriteObserverModel(m, dir_ / "q.toml");
  const ObserverModel r = ReadObserverModel(dir_ / "q.toml");
  EXPECT_EQ(r.worth, m.worth);
  EXPECT_EQ(r.question_worth, m.question_worth);
  EXPECT_EQ(ForQuestion(r, "lipsync").worth.at("ours"), 0.75);
  EXPECT_EQ(ForQuestion(r, "lipsync").worth.at("baseline"), -0.5);
  EXPECT_EQ(ForQuestion(r, "other").worth.at("ours"), 0.25);
  const ObserverModel typed =
      ReadObserverModel(Write("[worth]\nours = 0.5\n[worth.lipsync]\nours = 1.5\n"));
  EXPECT_EQ(typed.worth.at("ours"), 0.5);
  EXPECT_EQ(typed.question_worth.at("lipsync").at("ours"), 1.5);
  EXPECT_NE(Error("[worth.lipsync]\nours = \"high\"\n").find("observer.toml:2"), std::string::npos);
}

TEST_F(ObserverFileTest, AMissingKeyKeepsTheDefault) {
  const ObserverModel r = ReadObserverModel(Write("[preference]\nintercept = 1.0\n"));
  const ObserverModel d;
  EXPECT_EQ(r.intercept, 1.0);
  EXPECT_EQ(r.speed_slope, d.speed_slope);
  EXPECT_EQ(r.lapse, d.lapse);
  EXPECT_EQ(r.rt_mu, d.rt_mu);
}

TEST_F(ObserverFileTest, BadFilesAreNamedWithTheirLine) {
  EXPECT_NE(Error("[preference]\nintercpt = 1\n").find("observer.toml:2: unknown key 'intercpt'"),
            std::string::npos);
  EXPECT_NE(Error("\n[colour]\nx = 1\n").find("observer.toml:2: unknown table [colour]"),
            std::string::npos);
  EXPECT_NE(Error("[preference]\nlapse = 1.5\n").find("observer.toml:2: 'lapse'"),
            std::string::npos);
  EXPECT_NE(Error("[preference]\nbias_sd = -0.1\n").find("out of range"), std::string::npos);
  EXPECT_NE(Error("[preference]\nintercept = nan\n").find("must be a finite number"),
            std::string::npos);
  EXPECT_NE(Error("[preference]\nintercept = \"high\"\n").find("must be a finite number"),
            std::string::npos);
  EXPECT_NE(Error("[worth]\nours = inf\n").find("observer.toml:2:"), std::string::npos);
  EXPECT_NE(Error("preference = 1\n").find("must be a table"), std::string::npos);
  EXPECT_NE(Error("[preference\n").find("observer.toml:1:"), std::string::npos);
  EXPECT_THROW(ReadObserverModel(dir_ / "absent.toml"), InputError);
}

}  // namespace
}  // namespace facestudy::simulate
