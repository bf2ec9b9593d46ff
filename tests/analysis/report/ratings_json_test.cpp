// results.json of a rating study: two questions (five points and a slider) over two blocks,
// analysed as `analyze --ratings` does; the file read back as a program reads it: the
// counts, each condition's MOS equal to the analysis's, each model's terms with their
// numbers, the consistency of the participants who rated a clip twice, and null where a
// number is not finite.
#include "analysis/report/ratings_json.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "analysis/study/rating_consistency.h"
#include "tests/temp_dir.h"

namespace facestudy::report {
namespace {

using RatingsJson = test::TempDir;

study::RatingsTable TwoQuestions() {
  study::RatingsTable t;
  t.questions = {"quality", "realism"}, t.conditions = {"base", "ours"};
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.7);
  for (int p = 1; p <= 8; ++p)
    for (int b = 1; b <= 2; ++b)
      for (int i = 1; i <= 4; ++i)
        for (const std::string c : {"base", "ours"}) {
          const double q = c == "ours" ? 3.8 : 3.0;
          const std::string id = "P" + std::to_string(p), item = "I" + std::to_string(i);
          t.ratings.push_back(
              {id, item, c, "quality", std::clamp(std::round(q + noise(rng)), 1.0, 5.0), 0, b});
          t.ratings.push_back({id, item, c, "realism", 20 * q + 7.3 * noise(rng), 0, b});
        }
  return t;
}

TEST_F(RatingsJson, TheFileHoldsWhatTheAnalysisFoundAndNullForNoNumber) {
  const study::RatingsTable t = TwoQuestions();
  RatingsReportInput in{
      &t, study::MeanOpinionScores(t), {}, "", study::FitRatingModels(t), {}, true, {}};
  in.consistency = study::RatingConsistency(t);
  in.subjects = study::FitSubjectModels(t);
  WriteRatingsJson(in, dir_);
  std::ifstream f(dir_ / "results.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["analysis"], "ratings");
  EXPECT_EQ(j["ratings"], t.ratings.size());
  EXPECT_EQ(j["participants"], 8);
  EXPECT_EQ(j["items"], 4);
  EXPECT_TRUE(j["reference"].is_null());
  size_t k = 0;
  for (const study::Mos& m : in.mos) {
    if (!m.item.empty()) continue;
    ASSERT_LT(k, j["mos"].size());
    EXPECT_EQ(j["mos"][k]["condition"], m.condition);
    EXPECT_DOUBLE_EQ(j["mos"][k]["mean"].get<double>(), m.mean);
    ++k;
  }
  EXPECT_EQ(k, j["mos"].size());
  ASSERT_EQ(j["models"].size(), 2u);
  const nlohmann::json& ordinal = j["models"][0];
  EXPECT_EQ(ordinal["model"], "cumulative link mixed model (logit, Laplace)");
  EXPECT_EQ(ordinal["terms"][0]["term"], "ours vs base");
  EXPECT_DOUBLE_EQ(ordinal["terms"][0]["p"].get<double>(), in.models[0].fit.p[0]);
  EXPECT_EQ(ordinal["thresholds"].size(), static_cast<size_t>(in.models[0].fit.thresholds.size()));
  const nlohmann::json& linear = j["models"][1];
  EXPECT_EQ(linear["model"], "linear mixed model (REML)");
  EXPECT_EQ(linear["terms"][1]["term"], "ours vs base");
  EXPECT_GT(linear["terms"][1]["estimate"].get<double>(), 0);
  ASSERT_EQ(j["consistency"].size(), 16u);  // 8 participants x 2 questions, 8 clips twice
  EXPECT_EQ(j["consistency"][0]["cells"], 8);
  EXPECT_EQ(j["subject_model"].size(), 2u);
  // A participant whose two blocks agree exactly has no spread to correlate: null.
  study::RatingsTable flat;
  flat.questions = {"q"}, flat.conditions = {"a", "b"};
  for (int b = 1; b <= 2; ++b)
    for (const char* c : {"a", "b"})
      for (const char* i : {"I1", "I2", "I3"}) flat.ratings.push_back({"P1", i, c, "q", 3, 0, b});
  RatingsReportInput none{&flat, {}, {}, "", {}, {}, true, {}};
  none.consistency = study::RatingConsistency(flat);
  std::filesystem::create_directories(dir_ / "flat");
  WriteRatingsJson(none, dir_ / "flat");
  std::ifstream g(dir_ / "flat" / "results.json");
  EXPECT_TRUE(nlohmann::json::parse(g)["consistency"][0]["r"].is_null());
}

}  // namespace
}  // namespace facestudy::report
