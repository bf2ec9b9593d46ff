#pragma once
// The plain tables a study analysis takes, in the export's column names, so data from
// another lab or another runner can be analysed the same way:
//   trials        participant,expression,block,trial,a_side,response,chose_a,rt_s
//   participants
//   participant,gender,age,exp_games,exp_graphics,exp_facial_animation,exp_animated_movies metrics
//   expression,duration_s,head_speed_mm_s,mesh_difference_mm  (or a manifest.json)

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace facestudy::study {

struct Trial {
  std::string participant, expression;
  int block = 0, trial = 0;
  bool a_left = false;         // a_side == left
  bool response_left = false;  // response == left
  int chose_a = 0;             // 0/1
  double rt_s = std::nan("");  // may be empty
};

struct ParticipantInfo {
  std::string participant, gender;  // gender as written ("male", "female", "m", "f", ...)
  double age = std::nan("");
  // exp_games, exp_graphics, exp_facial_animation, exp_animated_movies (1-5 or NaN)
  double experience[4] = {std::nan(""), std::nan(""), std::nan(""), std::nan("")};
};

inline const char* const kExperienceColumns[4] = {"exp_games", "exp_graphics",
                                                  "exp_facial_animation", "exp_animated_movies"};

struct ExpressionMetrics {
  std::string expression;
  double duration_s = std::nan(""), head_speed_mm_s = std::nan(""),
         mesh_difference_mm = std::nan("");
};

// The morph-weight time courses of one expression for both techniques (the paper's
// Figure 5), read from a stimulus set's weights CSVs.
struct WeightCourses {
  std::string expression;
  std::vector<double> time_s;
  std::vector<std::string> labels_a, labels_b;
  std::vector<std::vector<double>> a, b;  // per label, per frame
};

struct StudyTables {
  std::vector<Trial> trials;
  std::vector<ParticipantInfo> participants;  // may be empty
  std::vector<ExpressionMetrics> metrics;     // may be empty
  std::vector<std::string> notes;             // what the readers noticed
  std::optional<WeightCourses> figure5;       // when a stimulus manifest is at hand
};

// Reads the trial table. Throws InputError(file, line) for missing columns (naming them),
// a_side/response not left/right, chose_a not 0/1 or contradicting the two sides, and
// non-integer blocks or trials.
std::vector<Trial> ReadTrials(const std::filesystem::path& path);
std::vector<ParticipantInfo> ReadParticipants(const std::filesystem::path& path);
// A metrics CSV, or a stimulus-set manifest.json (its "expressions" array).
std::vector<ExpressionMetrics> ReadMetrics(const std::filesystem::path& path);

// The weights of `expression` (or the first expression) of a stimulus manifest.json, from
// the CSVs it lists under "weights"; empty when the manifest has none.
std::optional<WeightCourses> ReadWeightCourses(const std::filesystem::path& manifest,
                                               const std::string& expression);

// 1 for male, 0 for female, NaN otherwise (case-insensitive "male"/"m", "female"/"f").
double MaleCode(const std::string& gender);

}  // namespace facestudy::study
