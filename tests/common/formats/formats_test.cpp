// The formats layer: every file passed between the stages reads back what was written,
// and a broken one is an InputError naming the file and the key or line.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/text_fields.h"
#include "facestudy/formats/ground_truth.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "facestudy/formats/study_tables.h"
#include "facestudy/formats/weights_table.h"
#include "tests/temp_dir.h"

namespace facestudy::formats {
namespace {

namespace fs = std::filesystem;

class FormatsTest : public test::TempDir {
 protected:
  std::string Read(const std::string& name) {
    std::ifstream in(dir_ / name, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  // The message of the InputError `f` throws; a failure when it throws none.
  template <typename F>
  std::string ErrorOf(F f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return "";
  }
};

StimulusManifest TwoExpressions() {
  StimulusManifest m;
  m.generator = "test";
  m.width = 480, m.height = 640, m.motion_blur_subframes = 4;
  m.basis = {"AU01", "AU12"};
  for (const char* name : {"Happy", "Sad, \"really\""}) {
    ManifestExpression e;
    e.name = name;
    e.movies = {{"A", std::string(name) + "_A.mp4"}, {"B", std::string(name) + "_B.mp4"}};
    e.frames = 90, e.duration_s = 3.0, e.head_speed_mm_s = 41.25, e.mesh_difference_mm = 0.5;
    e.residual_mm_rms = {{"A", 0.4}, {"B", 0.9}, {"A-raw", 0.45}};
    e.face_coverage_start = {{"A", 0.5}, {"B", 0.51}};
    e.peak_frame_120hz = 200;
    e.weights = {{"A", "weights/a.csv"}};
    m.expressions.push_back(e);
  }
  return m;
}

TEST_F(FormatsTest, ManifestRoundTripsAndRewritesTheSameBytes) {
  WriteStimulusManifest(TwoExpressions(), dir_ / "manifest.json");
  const StimulusManifest m = ReadStimulusManifest(dir_ / "manifest.json");
  ASSERT_EQ(m.expressions.size(), 2u);
  EXPECT_EQ(m.basis, (std::vector<std::string>{"AU01", "AU12"}));
  EXPECT_EQ(m.motion_blur_subframes, 4);
  const ManifestExpression* sad = m.Find("Sad, \"really\"");
  ASSERT_NE(sad, nullptr);
  EXPECT_EQ(sad->Movie("B"), "Sad, \"really\"_B.mp4");
  EXPECT_DOUBLE_EQ(sad->head_speed_mm_s, 41.25);
  EXPECT_EQ(sad->peak_frame_120hz, 200);
  EXPECT_EQ(sad->weights.at("A"), "weights/a.csv");
  EXPECT_DOUBLE_EQ(sad->residual_mm_rms.at("A-raw"), 0.45);
  const std::string bytes = Read("manifest.json");
  WriteStimulusManifest(m, dir_ / "manifest.json");
  EXPECT_EQ(Read("manifest.json"), bytes);
}

TEST_F(FormatsTest, AHandMadeManifestNeedsOnlyNamesAndMovies) {
  Write("m.json",
        R"({"expressions": [{"name": "Happy", "movies": {"A": "a.mp4", "B": "b.mp4"}}]})");
  const StimulusManifest m = ReadStimulusManifest(dir_ / "m.json");
  ASSERT_EQ(m.expressions.size(), 1u);
  EXPECT_TRUE(std::isnan(m.expressions[0].head_speed_mm_s));
  EXPECT_EQ(m.fps, 30);
}

TEST_F(FormatsTest, ABrokenManifestNamesTheFileAndTheKey) {
  auto error = [&](const std::string& text) {
    Write("m.json", text);
    return ErrorOf([&] { ReadStimulusManifest(dir_ / "m.json"); });
  };
  const std::string movies = R"("movies": {"A": "a.mp4", "B": "b.mp4"})";
  std::string e = error(R"({"expressions": [{"name": "Happy", )" + movies +
                        R"(, "head_speed_mm_s": "fast"}]})");
  EXPECT_NE(e.find("m.json: expressions[0].head_speed_mm_s: is a string, not a number"),
            std::string::npos)
      << e;
  e = error(R"({"expressions": [{"name": "Happy", "movies": {"A": "a.mp4"}}]})");
  EXPECT_NE(e.find("expressions[0].movies.B: is missing"), std::string::npos) << e;
  e = error(R"({"expressions": [{"name": "Happy", )" + movies + "}, {\"name\": \"Happy\", " +
            movies + "}]}");
  EXPECT_NE(e.find("repeats the expression 'Happy'"), std::string::npos) << e;
  e = error(R"({"expressions": {}})");
  EXPECT_NE(e.find("expressions: is an object, not an array"), std::string::npos) << e;
  e = error("{\"expressions\": [");
  EXPECT_NE(e.find("is not valid JSON"), std::string::npos) << e;
  e = error(R"({"fps": 0, "expressions": []})");
  EXPECT_NE(e.find("fps: is not a frame rate"), std::string::npos) << e;
  // Magnitudes are never negative: a speed of -20 mm/s would turn a correlation around.
  e = error(R"({"expressions": [{"name": "Happy", )" + movies + R"(, "head_speed_mm_s": -20}]})");
  EXPECT_NE(e.find("expressions[0].head_speed_mm_s: is negative (-20)"), std::string::npos) << e;
  e = error(R"({"expressions": [{"name": "Happy", )" + movies +
            R"(, "residual_mm_rms": {"A": 0.1, "B": -0.1}}]})");
  EXPECT_NE(e.find("expressions[0].residual_mm_rms.B: is negative"), std::string::npos) << e;
}

// Schema 2: a lab's conditions, a reference clip, digests and covariates round trip; a
// schema-1 manifest is A against B.
TEST_F(FormatsTest, ASchemaTwoManifestKeepsConditionsReferenceDigestsAndCovariates) {
  StimulusManifest m = TwoExpressions();
  m.conditions = {"ours", "A", "B"};
  for (auto& e : m.expressions) {
    e.movies["ours"] = e.name + "_ours.mp4";
    e.reference = "ref/" + e.name + ".mp4";
    e.sha256["ours"] = std::string(64, 'a');
    e.covariates["speed"] = 12.5;
    e.condition_covariates["render_ms"] = {{"ours", 3}, {"A", 1}};
    e.capture_format = "live-link-face", e.capture_mapping = "ARKit blendshapes -> FACS AUs";
  }
  WriteStimulusManifest(m, dir_ / "manifest.json");
  const StimulusManifest r = ReadStimulusManifest(dir_ / "manifest.json");
  EXPECT_EQ(r.schema, 2);
  EXPECT_EQ(r.conditions, m.conditions);
  const ManifestExpression& e = r.expressions[0];
  EXPECT_EQ(e.Movie("ours"), "Happy_ours.mp4");
  EXPECT_EQ(e.reference, "ref/Happy.mp4");
  EXPECT_EQ(e.sha256.at("ours"), std::string(64, 'a'));
  EXPECT_DOUBLE_EQ(e.covariates.at("speed"), 12.5);
  EXPECT_DOUBLE_EQ(e.condition_covariates.at("render_ms").at("ours"), 3);
  EXPECT_EQ(e.capture_format, "live-link-face");
  EXPECT_EQ(e.capture_mapping, "ARKit blendshapes -> FACS AUs");
  const std::string bytes = Read("manifest.json");
  WriteStimulusManifest(r, dir_ / "manifest.json");
  EXPECT_EQ(Read("manifest.json"), bytes);
  Write("m.json", R"({"expressions": [{"name": "H", "movies": {"A": "a.mp4", "B": "b.mp4"}}]})");
  const StimulusManifest old = ReadStimulusManifest(dir_ / "m.json");
  EXPECT_EQ(old.schema, 1);
  EXPECT_EQ(old.conditions, (std::vector<std::string>{"A", "B"}));
}

TEST_F(FormatsTest, ASchemaTwoManifestWithoutItsConditionsIsRefused) {
  auto error = [&](const std::string& top, const std::string& item) {
    Write("m.json",
          "{\"schema\": 2, " + top + "\"expressions\": [{\"name\": \"H\", " + item + "}]}");
    return ErrorOf([&] { ReadStimulusManifest(dir_ / "m.json"); });
  };
  const std::string two = R"("conditions": ["X", "Y"], )";
  std::string e = error(two, R"("movies": {"X": "x.mp4"})");
  EXPECT_NE(e.find("expressions[0].movies.Y: is missing"), std::string::npos) << e;
  e = error(two, R"("movies": {"X": "x.mp4", "Y": "y.mp4", "Z": "z.mp4"})");
  EXPECT_NE(e.find("movies.Z: is a movie of a condition the set does not list"), std::string::npos)
      << e;
  e = error(R"("conditions": ["X"], )", R"("movies": {"X": "x.mp4"})");
  EXPECT_NE(e.find("conditions: lists fewer than two"), std::string::npos) << e;
  e = error(R"("conditions": ["X", "X"], )", R"("movies": {"X": "x.mp4"})");
  EXPECT_NE(e.find("repeats the condition 'X'"), std::string::npos) << e;
  e = error(R"("conditions": ["X", "reference"], )", R"("movies": {"X": "x.mp4"})");
  EXPECT_NE(e.find("is not a condition name"), std::string::npos) << e;
  e = error(two, R"("movies": {"X": "x.mp4", "Y": "y.mp4"}, "sha256": {"X": "12"})");
  EXPECT_NE(e.find("sha256.X: is not a SHA-256 digest"), std::string::npos) << e;
  e = error(two, R"("movies": {"X": "x.mp4", "Y": "../y.mp4"})");
  EXPECT_NE(e.find("m.json"), std::string::npos) << e;
  Write("m.json", R"({"schema": 3, "expressions": []})");
  e = ErrorOf([&] { ReadStimulusManifest(dir_ / "m.json"); });
  EXPECT_NE(e.find("schema: is 3"), std::string::npos) << e;
}

GroundTruth SmallTruth() {
  GroundTruth gt;
  gt.generator = "test";
  gt.seed = 7;
  gt.marker_noise_mm = 0.2;
  gt.au_names["AU12"] = "Lip Corner Puller";
  gt.face_markers = {"M1", "M2"};
  gt.head_markers = {"HEADL"};
  gt.actions = {"AU12"};
  gt.gain["AU12"] = 1.5;
  gt.recorded_peak_intensity["AU12"] = 0.9;
  GroundTruthRecording r;
  r.name = "Happy", r.file = "mocap/takes/happy.c3d", r.frames = 3, r.duration_s = 0.025;
  r.recipe = "6+12";
  r.weights["AU12"] = {0, 0.5, 1};
  r.unmodelled["AU16"] = {0, 0.1, 0};
  r.head_rotation_vector_rad = {{0, 0, 0}, {0, 0.01, 0}, {0, 0.02, 0}};
  r.head_translation_mm = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  r.dropped = {{"M2", 1, 2}};
  gt.recordings.push_back(r);
  return gt;
}

TEST_F(FormatsTest, GroundTruthRoundTrips) {
  WriteGroundTruth(SmallTruth(), dir_ / "gt.json");
  const GroundTruth gt = ReadGroundTruth(dir_ / "gt.json");
  EXPECT_EQ(gt.seed, 7u);
  EXPECT_DOUBLE_EQ(gt.marker_noise_mm, 0.2);
  ASSERT_EQ(gt.recordings.size(), 1u);
  const auto& r = gt.recordings[0];
  EXPECT_FALSE(r.single_au);
  EXPECT_EQ(r.weights.at("AU12"), (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(r.head_translation_mm[2][0], 2.0);
  ASSERT_EQ(r.dropped.size(), 1u);
  EXPECT_EQ(r.dropped[0].marker, "M2");
  const std::string bytes = Read("gt.json");
  WriteGroundTruth(gt, dir_ / "gt.json");
  EXPECT_EQ(Read("gt.json"), bytes);
}

TEST_F(FormatsTest, ABrokenGroundTruthNamesTheKey) {
  WriteGroundTruth(SmallTruth(), dir_ / "gt.json");
  std::string text = Read("gt.json");
  const std::string course = "\"AU12\": [\n     0.0,\n     0.5,\n     1.0\n    ]";
  ASSERT_NE(text.find(course), std::string::npos) << text;
  text.replace(text.find(course), course.size(), "\"AU12\": [0.0, 0.5]");
  Write("gt.json", text);
  const std::string e = ErrorOf([&] { ReadGroundTruth(dir_ / "gt.json"); });
  EXPECT_NE(e.find("recordings[0].weights.AU12: has 2 values for 3 frames"), std::string::npos)
      << e;
}

TEST_F(FormatsTest, TrialAndParticipantTablesRoundTripWithQuotes) {
  std::vector<Trial> trials{{"S01", "Sad, \"really\"", 1, 1, true, false, 0, 0.75},
                            {"S01", "Happy", 1, 2, false, false, 1, std::nan("")}};
  WriteTrials(trials, dir_ / "trials.csv");
  const std::vector<Trial> back = ReadTrials(dir_ / "trials.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].expression, "Sad, \"really\"");
  EXPECT_DOUBLE_EQ(back[0].rt_s, 0.75);
  EXPECT_TRUE(std::isnan(back[1].rt_s));
  EXPECT_EQ(back[1].chose_a, 1);
  ParticipantInfo p;
  p.participant = "S01";
  p.answers = {{"gender", "she said \"f\", then m"}, {"age", "27"}, {"familiarity", "3"}};
  ParticipantInfo q;
  q.participant = "S02", q.answers = {{"age", "31"}, {"handedness", "left"}};
  const std::vector<std::string> columns = ParticipantColumns({p, q}, {"age"});
  EXPECT_EQ(columns, (std::vector<std::string>{"age", "gender", "familiarity", "handedness"}));
  WriteParticipants({p, q}, columns, dir_ / "participants.csv");
  EXPECT_EQ(Read("participants.csv"),
            "participant,age,gender,familiarity,handedness\n"
            "S01,27,\"she said \"\"f\"\", then m\",3,\n"
            "S02,31,,,left\n");
  const auto ps = ReadParticipants(dir_ / "participants.csv");
  ASSERT_EQ(ps.size(), 2u);
  EXPECT_EQ(ps[0].Answer("gender"), p.Answer("gender"));
  EXPECT_EQ(ps[0].Answer("age"), "27");
  EXPECT_EQ(ps[0].Answer("handedness"), "");
  EXPECT_EQ(ps[1].Answer("handedness"), "left");
  EXPECT_EQ(ps[1].line, 3);
}

// A trial of two questions is two rows of the table and one trial.
TEST_F(FormatsTest, TrialsAreCountedOnceWhateverTheirQuestions) {
  Trial a{"S01", "Happy", 1, 1, false, true, 0, 0.5};
  a.question = "lipsync";
  Trial b = a;
  b.question = "realism";
  Trial c = a;
  c.trial = 2;
  Trial d = a;
  d.participant = "S02";
  EXPECT_EQ(CountTrials({a, b, c, d}), 3u);
  EXPECT_EQ(CountTrials({}), 0u);
}

// The trials table of a study of several questions reads back: a row per trial and
// question, the same question of a trial twice refused, a question id that is no id
// (it names the report's files) refused.
TEST_F(FormatsTest, TrialsOfSeveralQuestionsRoundTrip) {
  Trial a{"S01", "Happy", 1, 1, false, true, 0, 0.5};
  a.question = "lipsync";
  Trial b = a;
  b.question = "realism", b.response_left = false, b.chose_a = 1;
  WriteTrials({a, b}, dir_ / "q.csv");
  const std::vector<Trial> back = ReadTrials(dir_ / "q.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].question, "lipsync");
  EXPECT_EQ(back[1].question, "realism");
  EXPECT_EQ(back[1].chose_a, 1);
  const std::string head =
      "participant,expression,block,trial,a_side,response,chose_a,rt_s,question\n";
  Write("d.csv",
        head + "S01,Happy,1,1,left,left,1,0.5,lipsync\nS01,Happy,1,1,left,left,1,0.5,lipsync\n");
  std::string e = ErrorOf([&] { ReadTrials(dir_ / "d.csv"); });
  EXPECT_NE(e.find("d.csv:3: participant S01, block 1, trial 1, question lipsync again"),
            std::string::npos)
      << e;
  Write("b.csv", head + "S01,Happy,1,1,left,left,1,0.5,../x\n");
  e = ErrorOf([&] { ReadTrials(dir_ / "b.csv"); });
  EXPECT_NE(e.find("b.csv:2: question '../x'"), std::string::npos) << e;
}

// The pair's conditions travel with each trial; the shown and chosen ones are written
// for people and checked on reading; a table without them is A against B.
TEST_F(FormatsTest, TrialsCarryTheirConditionsAndRefuseContradictions) {
  Trial t{"S01", "Happy", 1, 1, false, true, 0, 0.5};
  t.condition_a = "ours", t.condition_b = "base";
  WriteTrials({t}, dir_ / "trials.csv");
  const std::string text = Read("trials.csv");
  EXPECT_NE(text.find(",ours,base,base,ours,base\n"), std::string::npos) << text;
  const auto back = ReadTrials(dir_ / "trials.csv");
  EXPECT_EQ(back[0].condition_a, "ours");
  EXPECT_EQ(back[0].condition_b, "base");
  const std::string head =
      "participant,expression,block,trial,a_side,response,chose_a,rt_s,condition_a,condition_b,"
      "chosen_condition\n";
  Write("t.csv", head + "S01,Happy,1,1,left,left,1,0.5,ours,base,base\n");
  std::string e = ErrorOf([&] { ReadTrials(dir_ / "t.csv"); });
  EXPECT_NE(e.find("t.csv:2: chosen_condition 'base' contradicts"), std::string::npos) << e;
  Write("t.csv", head + "S01,Happy,1,1,left,left,1,0.5,ours,ours,ours\n");
  e = ErrorOf([&] { ReadTrials(dir_ / "t.csv"); });
  EXPECT_NE(e.find("t.csv:2: the pair compares 'ours' with itself"), std::string::npos) << e;
  Write("t.csv",
        "participant,expression,block,trial,a_side,response,chose_a,rt_s,condition_a\n"
        "S01,Happy,1,1,left,left,1,0.5,ours\n");
  e = ErrorOf([&] { ReadTrials(dir_ / "t.csv"); });
  EXPECT_NE(e.find("condition_a and condition_b go together"), std::string::npos) << e;
  Write("t.csv",
        "participant,expression,block,trial,a_side,response,chose_a,rt_s\n"
        "S01,Happy,1,1,left,left,1,0.5\n");
  EXPECT_EQ(ReadTrials(dir_ / "t.csv")[0].condition_b, "B");
}

// catch_correct: written only when some trial is a catch trial (a table without them keeps
// its bytes), read back, empty for the others; a value other than 0, 1 or empty refused.
TEST_F(FormatsTest, CatchTrialsCarryWhetherTheyWereAnsweredRight) {
  Trial t{"S01", "Happy", 1, 1, true, true, 1, 0.5};
  Trial c{"S01", "Happy", 1, 2, false, true, 0, 0.4};
  c.condition_a = "ours", c.condition_b = "frozen", c.catch_correct = 0;
  WriteTrials({t}, dir_ / "plain.csv");
  EXPECT_EQ(Read("plain.csv").find("catch_correct"), std::string::npos);
  WriteTrials({t, c}, dir_ / "trials.csv");
  const std::string text = Read("trials.csv");
  EXPECT_NE(text.find(",chosen_condition,catch_correct\n"), std::string::npos) << text;
  EXPECT_NE(text.find(",A,B,A,B,A,\n"), std::string::npos) << text;  // not a catch: empty
  EXPECT_NE(text.find(",ours,frozen,frozen,ours,frozen,0\n"), std::string::npos) << text;
  const auto back = ReadTrials(dir_ / "trials.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].catch_correct, -1);
  EXPECT_EQ(back[1].catch_correct, 0);
  EXPECT_EQ(ReadTrials(dir_ / "plain.csv")[0].catch_correct, -1);
  const std::string head =
      "participant,expression,block,trial,a_side,response,chose_a,rt_s,catch_correct\n";
  Write("t.csv", head + "S01,Happy,1,1,left,left,1,0.5,1\nS01,Happy,1,2,left,left,1,0.5,\n");
  EXPECT_EQ(ReadTrials(dir_ / "t.csv")[0].catch_correct, 1);
  EXPECT_EQ(ReadTrials(dir_ / "t.csv")[1].catch_correct, -1);
  Write("t.csv", head + "S01,Happy,1,1,left,left,1,0.5,yes\n");
  const std::string e = ErrorOf([&] { ReadTrials(dir_ / "t.csv"); });
  EXPECT_NE(e.find("t.csv:2: catch_correct 'yes' is not 0 or 1 (empty for a trial that is not "
                   "a catch trial)"),
            std::string::npos)
      << e;
}

// Values no study can hold: a negative reaction time, block or trial number, an age out of
// a lifetime, an experience rating off its 1-5 scale. Each is one line naming the row.
TEST_F(FormatsTest, TrialAndParticipantValuesOutsideTheirRangeAreRefusedWithTheirRow) {
  const std::string head = "participant,expression,block,trial,a_side,response,chose_a,rt_s\n";
  Write("t.csv", head + "S01,Happy,1,1,left,left,1,0.5\nS01,Happy,1,2,left,left,1,-0.2\n");
  std::string e = ErrorOf([&] { ReadTrials(dir_ / "t.csv"); });
  EXPECT_NE(e.find("t.csv:3: rt_s '-0.2' is negative"), std::string::npos) << e;
  Write("t.csv", head + "S01,Happy,-1,1,left,left,1,0.5\n");
  e = ErrorOf([&] { ReadTrials(dir_ / "t.csv"); });
  EXPECT_NE(e.find("t.csv:2: block '-1' is not a block number"), std::string::npos) << e;
  Write("t.csv", head + "S01,Happy,1,0,left,left,1,0.5\n");
  e = ErrorOf([&] { ReadTrials(dir_ / "t.csv"); });
  EXPECT_NE(e.find("t.csv:2: trial '0' is not a trial number"), std::string::npos) << e;
  Write("t.csv", head + "S01,Happy,1,1,left,left,1,0\n");  // 0 s is a (fast) time
  EXPECT_DOUBLE_EQ(ReadTrials(dir_ / "t.csv")[0].rt_s, 0.0);
  // A participants table is checked against the questionnaire that declares its columns.
  const std::string people = "participant,gender,age,exp_games\n";
  QuestionnaireItem gender{"gender", "Gender", "choice", {"female", "male"}};
  QuestionnaireItem age{"age", "Age", "number"};
  age.minimum = 0, age.maximum = 150, age.unit = "years";
  QuestionnaireItem games{"exp_games", "Games", "scale"};
  const std::vector<QuestionnaireItem> items{gender, age, games};
  Write("p.csv", people + "S01,female,30,1\nS02,male,31,6\n");
  auto ps = ReadParticipants(dir_ / "p.csv");
  e = ErrorOf([&] { CheckParticipantAnswers(ps, items, "p.csv"); });
  EXPECT_NE(e.find("p.csv:3: exp_games '6' is not one of its options: 1, 2, 3, 4, 5"),
            std::string::npos)
      << e;
  Write("p.csv", people + "S01,female,-3,1\n");
  ps = ReadParticipants(dir_ / "p.csv");
  e = ErrorOf([&] { CheckParticipantAnswers(ps, items, "p.csv"); });
  EXPECT_NE(e.find("p.csv:2: age '-3' must be a number from 0 to 150"), std::string::npos) << e;
  Write("p.csv", people + "S01,f,30,1\n");
  ps = ReadParticipants(dir_ / "p.csv");
  e = ErrorOf([&] { CheckParticipantAnswers(ps, items, "p.csv"); });
  EXPECT_NE(e.find("p.csv:2: gender 'f' is not one of its options: female, male"),
            std::string::npos)
      << e;
  Write("p.csv", people + "S01,,,\n");  // unanswered items stay unanswered
  ps = ReadParticipants(dir_ / "p.csv");
  EXPECT_NO_THROW(CheckParticipantAnswers(ps, items, "p.csv"));
  EXPECT_EQ(ps[0].Answer("age"), "");
  Write("p.csv", people + "S01,,,\nS01,,,\n");
  e = ErrorOf([&] { ReadParticipants(dir_ / "p.csv"); });
  EXPECT_NE(e.find("p.csv:3: participant 'S01' is listed twice (also on line 2)"),
            std::string::npos)
      << e;
}

TEST_F(FormatsTest, WeightsTablesRoundTripAndRefuseFramesOutOfOrder) {
  WeightsTable t;
  t.rate_hz = 120;
  t.labels = {"AU01", "AU12"};
  t.weights = {{0.0, 0.5}, {0.25, 1.0}, {0.125, 0.75}};
  t.residual_mm = {0.1, NAN, 0.3};
  WriteWeightsCsv(t, dir_ / "w.csv");
  const std::string text = FormatWeightsCsv(t);
  EXPECT_EQ(text.substr(0, text.find('\n')), "frame,time_s,AU01,AU12,residual_mm");
  EXPECT_NE(text.find("1,0.008333,0.250000,1.000000,\n"), std::string::npos);  // no residual
  const WeightsTable back = ReadWeightsCsv(dir_ / "w.csv");
  EXPECT_NEAR(back.rate_hz, 120, 0.2);  // from time_s as written (%.6f)
  EXPECT_EQ(back.labels, t.labels);
  EXPECT_EQ(back.weights, t.weights);
  EXPECT_DOUBLE_EQ(back.residual_mm[0], 0.1);
  EXPECT_TRUE(std::isnan(back.residual_mm[1]));
  EXPECT_EQ(FormatWeightsCsv(ReadWeightsCsv(dir_ / "w.csv", 120)), text);  // the same bytes
  std::ofstream(dir_ / "bad.csv") << "frame,time_s,AU01\n0,0,0.1\n2,0.1,0.2\n";
  try {
    ReadWeightsCsv(dir_ / "bad.csv");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
  }
  std::ofstream(dir_ / "none.csv") << "frame,time_s\n0,0\n";
  EXPECT_THROW(ReadWeightsCsv(dir_ / "none.csv"), InputError);
}

TEST_F(FormatsTest, PreferenceScoresAreCountedOnceInTheOrdersAsked) {
  std::vector<Trial> trials{{"S02", "Happy", 1, 1, true, true, 1, 1},
                            {"S02", "Happy", 2, 2, true, false, 0, 1},
                            {"S01", "Sad", 1, 1, true, true, 1, 1},
                            {"S03", "Sad", 1, 1, true, true, 1, 1}};
  const PreferenceScores s = ScorePreferences(trials, {"S01", "S02"}, {"Sad", "Happy"});
  EXPECT_EQ(s.score[0][0], 1.0);
  EXPECT_TRUE(std::isnan(s.score[0][1]));
  EXPECT_EQ(s.score[1][1], 0.5);
  WritePreferenceScores(s, dir_ / "scores.csv");
  EXPECT_EQ(Read("scores.csv"), "participant,Sad,Happy\nS01,1,\nS02,,0.5\n");
}

// A named pipe given as a file: refused by name before it is opened (opening it would
// wait for a writer for ever). Should a reader open it after all, a helper thread plays
// the writer and closes at once, so that the test fails on the message, never hangs.
TEST_F(FormatsTest, ANamedPipeIsRefusedBeforeItIsOpened) {
  const fs::path fifo = dir_ / "trials.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::atomic<bool> done{false};
  std::thread writer([&] {
    while (!done) {
      const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);  // only with a reader
      if (fd >= 0) ::close(fd);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  for (const auto& read : std::vector<std::function<void()>>{[&] { ReadWholeFile(fifo.string()); },
                                                             [&] { ReadCsvTable(fifo); },
                                                             [&] { ReadStimulusManifest(fifo); }}) {
    const std::string e = ErrorOf(read);
    EXPECT_NE(e.find("trials.csv: is a named pipe, not a regular file"), std::string::npos) << e;
  }
  EXPECT_NE(ErrorOf([&] { ReadWholeFile(dir_.string()); }).find("is a folder"), std::string::npos);
  done = true;
  writer.join();
}

TEST(Csv, WriterQuotesWhatTheReaderNeeds) {
  EXPECT_EQ(CsvField("plain"), "plain");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvField("two\nlines"), "\"two\nlines\"");
  const std::vector<std::vector<std::string>> rows{{"h1", "h2"}, {"x,\"y\"", "two\nlines"}};
  const CsvTable t = ParseCsvTable(FormatCsv(rows), "mem");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0], rows[1]);
  EXPECT_THROW(FormatTsv({{"a\tb"}}), std::invalid_argument);
}

}  // namespace
}  // namespace facestudy::formats
