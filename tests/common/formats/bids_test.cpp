// The BIDS files of an export: the behavioural TSV and its sidecar read back what was
// written (conditions, design, focus losses, sessions), a file of an older facestudy
// reads as A against B, and participants.tsv and dataset_description.json say what BIDS
// asks of them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "facestudy/common/input_error.h"
#include "facestudy/formats/bids_beh.h"
#include "facestudy/formats/bids_dataset.h"
#include "tests/temp_dir.h"

namespace facestudy::formats {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class BidsTest : public test::TempDir {
 protected:
  std::string Read(const std::string& name) {
    std::ifstream in(dir_ / name, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  std::string ErrorOf(const fs::path& tsv) {
    try {
      ReadBehTsv(tsv);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return "";
  }
  static constexpr const char* kStem = "sub-S01/beh/sub-S01_task-curio_beh";
};

// Three conditions, "ours" the reference; a browser sitting and a lab one.
BehFiles ThreeConditions() {
  BehFiles f;
  f.participant = "S01", f.task = "curio";
  f.design.pairs = "reference", f.design.reference = "ours";
  f.design.conditions = {"ours", "A", "B"};
  f.design.condition_pairs = {{"ours", "A"}, {"ours", "B"}};
  BehSession web{1,         "browser", "Firefox", "browser", "paced-ok", "requestAnimationFrame",
                 "browser", "redrawn", "0.1.0",   59.94,     20};
  web.client = R"({"userAgent":"Firefox","devicePixelRatio":2,"screenWidth":1920,"pxPerMm":3.8})";
  f.sessions = {web,
                {2, "lab", "Mesa", "vsync", "vsync", "GLX_OML_sync_control", "normal", "kept",
                 "0.1.0", 60, 0}};
  f.rows = {{"Happy", 1, 1, true, false, 0, 0.8125, 2, 0, true, "ours", "A", "pairs", "ours", 3, 1},
            {"Happy", 1, 5, false, false, 1, std::nan(""), 0, 1, false, "B", "ours", "pairs",
             "ours", -1, 2}};
  return f;
}

TEST_F(BidsTest, BehaviouralFilesRoundTripConditionsDesignFocusAndSessions) {
  EXPECT_EQ(WriteBehFiles(ThreeConditions(), dir_), 2);
  const std::string text = Read(std::string(kStem) + ".tsv");
  // a_side right: B (condition_a) on the right, ours on the left; chose_a 1: B chosen.
  EXPECT_NE(text.find("Happy\t1\t5\tright\tright\t1\tn/a\t0\t1\t0\tB\tours\tours\tB\tB\tpairs\tours"
                      "\tn/a\t2\n"),
            std::string::npos)
      << text;
  const std::vector<BehRow> back = ReadBehTsv(dir_ / (std::string(kStem) + ".tsv"));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(back[0].a_left);
  EXPECT_DOUBLE_EQ(back[0].rt_s, 0.8125);
  EXPECT_TRUE(back[0].superseded);
  EXPECT_EQ(back[0].condition_a, "ours");
  EXPECT_EQ(back[0].condition_b, "A");
  EXPECT_EQ(back[0].reference, "ours");
  EXPECT_EQ(back[0].focus_lost, 3);
  EXPECT_EQ(back[0].session, 1);
  EXPECT_TRUE(std::isnan(back[1].rt_s));
  EXPECT_EQ(back[1].repeat_of, 1);
  EXPECT_EQ(back[1].focus_lost, -1);
  EXPECT_EQ(back[1].session, 2);
}

TEST_F(BidsTest, SidecarDescribesEveryColumnTheDesignAndEachSessionsEnvironment) {
  WriteBehFiles(ThreeConditions(), dir_);
  const json j = json::parse(Read(std::string(kStem) + ".json"));
  EXPECT_EQ(j["TaskName"], "curio");
  const std::string text = Read(std::string(kStem) + ".tsv");
  const std::string header = text.substr(0, text.find('\n'));
  size_t start = 0;
  for (size_t tab = 0; tab != std::string::npos; start = tab + 1) {
    tab = header.find('\t', start);
    const std::string column = header.substr(start, tab - start);
    EXPECT_TRUE(j.contains(column) && j[column].contains("Description")) << column;
  }
  EXPECT_EQ(j["left_condition"]["Levels"].size(), 3u);
  EXPECT_TRUE(j["left_condition"]["Levels"].contains("ours"));
  EXPECT_EQ(j["response_time"]["Units"], "s");
  EXPECT_EQ(j["Design"]["reference"], "ours");
  EXPECT_EQ(j["Design"]["condition_pairs"][1], json({"ours", "B"}));
  ASSERT_EQ(j["Sessions"].size(), 2u);
  EXPECT_EQ(j["Sessions"][0]["client"]["devicePixelRatio"], 2);
  EXPECT_EQ(j["Sessions"][0]["client"]["pxPerMm"], 3.8);
  EXPECT_DOUBLE_EQ(j["Sessions"][0]["measured_refresh_hz"].get<double>(), 59.94);
  EXPECT_FALSE(j["Sessions"][1].contains("client"));  // the lab presenter has none
}

// A file with catch trials has a catch column (the kind, or n/a) that the sidecar
// describes, and the catch clips as levels of the condition columns; a file without them
// has neither (its bytes stay as they were).
TEST_F(BidsTest, CatchTrialsAreMarkedOnlyWhereThereAreSome) {
  BehFiles f = ThreeConditions();
  WriteBehFiles(f, dir_);
  EXPECT_EQ(Read(std::string(kStem) + ".tsv").find("catch"), std::string::npos);
  EXPECT_FALSE(json::parse(Read(std::string(kStem) + ".json")).contains("catch"));
  BehRow c = f.rows[0];
  c.trial = 2, c.superseded = false, c.condition_a = "ours", c.condition_b = "frozen";
  c.catch_kind = "frozen";
  f.rows.insert(f.rows.begin() + 1, c);
  WriteBehFiles(f, dir_);
  const std::string text = Read(std::string(kStem) + ".tsv");
  EXPECT_NE(text.find("\tsession\tcatch\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\tours\tfrozen\tours\tfrozen\tfrozen\tpairs\tours\t3\t1\tfrozen\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\t2\tn/a\n"), std::string::npos) << text;  // the other rows: n/a
  const json j = json::parse(Read(std::string(kStem) + ".json"));
  ASSERT_TRUE(j.contains("catch"));
  EXPECT_TRUE(j["catch"]["Levels"].contains("frozen"));
  EXPECT_TRUE(j["chosen_condition"]["Levels"].contains("frozen"));
  EXPECT_TRUE(j["condition_b"]["Levels"].contains("identical"));
  EXPECT_TRUE(j["catch"]["Levels"].contains("offset"));
  const std::vector<BehRow> back = ReadBehTsv(dir_ / (std::string(kStem) + ".tsv"));
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0].catch_kind, "");
  EXPECT_EQ(back[1].catch_kind, "frozen");
  EXPECT_EQ(back[1].condition_b, "frozen");
  std::string bad = text;
  bad.replace(bad.find("\tfrozen\n"), 8, "\tstill\n");
  EXPECT_NE(ErrorOf(Write("bad.tsv", bad))
                .find("bad.tsv:3: catch 'still' is not frozen, identical, offset "
                      "or n/a"),
            std::string::npos);
}

// A file whose trials played sound has an audio_offset_ms column (ms, or n/a for a
// silent trial) that the sidecar describes with its unit, and the session's sound output
// under Sessions; a silent file has neither.
TEST_F(BidsTest, SoundOffsetsAreWrittenOnlyWhereATrialPlayedSound) {
  BehFiles f = ThreeConditions();
  WriteBehFiles(f, dir_);
  EXPECT_EQ(Read(std::string(kStem) + ".tsv").find("audio_offset_ms"), std::string::npos);
  const json silent = json::parse(Read(std::string(kStem) + ".json"));
  EXPECT_FALSE(silent.contains("audio_offset_ms"));
  EXPECT_FALSE(silent["Sessions"][1].contains("audio"));
  f.rows[0].audio_offset_ms = -1.25;  // the sound 1.25 ms before frame 0
  f.sessions[1].audio = R"({"host_api":"ALSA","device":"null","rate":48000})";
  WriteBehFiles(f, dir_);
  const std::string text = Read(std::string(kStem) + ".tsv");
  EXPECT_NE(text.find("\tsession\taudio_offset_ms\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\tours\t3\t1\t-1.25\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\tn/a\t2\tn/a\n"), std::string::npos) << text;  // the silent trial
  const json j = json::parse(Read(std::string(kStem) + ".json"));
  EXPECT_EQ(j["audio_offset_ms"]["Units"], "ms");
  EXPECT_NE(j["audio_offset_ms"]["Description"].get<std::string>().find("frame 0"),
            std::string::npos);
  EXPECT_EQ(j["Sessions"][1]["audio"]["device"], "null");
  EXPECT_FALSE(j["Sessions"][0].contains("audio"));
  const std::vector<BehRow> back = ReadBehTsv(dir_ / (std::string(kStem) + ".tsv"));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_DOUBLE_EQ(back[0].audio_offset_ms, -1.25);
  EXPECT_TRUE(std::isnan(back[1].audio_offset_ms));
  std::string bad = text;
  bad.replace(bad.find("\t-1.25\n"), 7, "\tsoon\n");
  EXPECT_NE(ErrorOf(Write("bad.tsv", bad)).find("bad.tsv:2: audio_offset_ms 'soon'"),
            std::string::npos)
      << ErrorOf(Write("bad.tsv", bad));
}

TEST_F(BidsTest, AnOlderFileReadsAsAAgainstB) {
  const fs::path old = Write("old_beh.tsv",
                             "expression\tblock\ttrial\ta_side\tresponse\tchose_a\tresponse_time\t"
                             "refreshes_dropped\trepeat_of\tsuperseded\n"
                             "Happy\t1\t1\tleft\tright\t0\t0.5000\t0\tn/a\t0\n");
  const std::vector<BehRow> back = ReadBehTsv(old);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].condition_a, "A");
  EXPECT_EQ(back[0].condition_b, "B");
  EXPECT_EQ(back[0].design, "pairs");
  EXPECT_EQ(back[0].reference, "");
  EXPECT_EQ(back[0].focus_lost, -1);
  EXPECT_EQ(back[0].session, 0);
}

TEST_F(BidsTest, BadRowsNameTheFileAndLine) {
  WriteBehFiles(ThreeConditions(), dir_);
  const std::string text = Read(std::string(kStem) + ".tsv");
  const std::string header = text.substr(0, text.find('\n') + 1);
  const std::string good =
      "Happy\t1\t1\tleft\tleft\t1\t0.5\t0\tn/a\t0\tours\tA\tours\tA\tours\tpairs\tn/a\t0\t1\n";
  EXPECT_TRUE(ReadBehTsv(Write("good.tsv", header + good))[0].chose_a);
  auto with = [&](const std::string& from, const std::string& to) {
    std::string row = good;
    row.replace(row.find(from), from.size(), to);
    return Write("bad.tsv", header + good + row);
  };
  EXPECT_NE(ErrorOf(with("\tours\tA\tours", "\tours\tA\tA"))
                .find("bad.tsv:3: left_condition 'A' contradicts a_side, chose_a and the pair"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with("left\tleft", "up\tleft")).find("bad.tsv:3: a_side 'up' is not left"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with("pairs", "triples")).find("bad.tsv:3: design 'triples'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with("n/a\t0\t1\n", "n/a\t-2\t1\n")).find("bad.tsv:3: focus_lost -2 < 0"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf(with("\tours\tA\t", "\tA\tA\t")).find("bad.tsv:3: the pair compares 'A' with itself"),
      std::string::npos);
  const fs::path one = Write("one.tsv",
                             "expression\tblock\ttrial\ta_side\tresponse\tchose_a\tresponse_time\t"
                             "refreshes_dropped\trepeat_of\tsuperseded\tcondition_a\n"
                             "Happy\t1\t1\tleft\tright\t0\t0.5\t0\tn/a\t0\tA\n");
  EXPECT_NE(ErrorOf(one).find("one.tsv:1: condition_a and condition_b go together"),
            std::string::npos);
}

TEST_F(BidsTest, DesignJsonRoundTripsAndADamagedOneIsRefused) {
  const BehDesign d = ThreeConditions().design;
  const BehDesign back = ParseDesignJson(DesignJson(d), "study.sqlite");
  EXPECT_EQ(back.pairs, "reference");
  EXPECT_EQ(back.reference, "ours");
  EXPECT_EQ(back.conditions, d.conditions);
  EXPECT_EQ(back.condition_pairs, d.condition_pairs);
  EXPECT_EQ(ParseDesignJson(DesignJson(BehDesign{}), "s").reference, "");
  EXPECT_THROW(ParseDesignJson("{\"kind\": 3}", "study.sqlite"), InputError);
  EXPECT_THROW(ParseDesignJson("not json", "study.sqlite"), InputError);
}

TEST_F(BidsTest, ParticipantsTsvRoundTripsWithItsSidecarAndDatasetDescription) {
  ParticipantsTable t;
  t.columns = {{"gender", "Gender", {{"female", "female"}, {"male", "male"}}},
               {"age", "Age in years"}};
  t.participants = {"S01", "S02"};
  t.values = {{"female", "31"}, {"male", ""}};
  EXPECT_EQ(WriteParticipantsTsv(t, dir_), 2);
  EXPECT_EQ(Read("participants.tsv"),
            "participant_id\tgender\tage\nsub-S01\tfemale\t31\nsub-S02\tmale\tn/a\n");
  const ParticipantsTable back = ReadParticipantsTsv(dir_ / "participants.tsv");
  EXPECT_EQ(back.participants, t.participants);
  EXPECT_EQ(back.values, t.values);
  const json side = json::parse(Read("participants.json"));
  EXPECT_EQ(side["gender"]["Levels"]["male"], "male");
  EXPECT_EQ(side["age"]["Description"], "Age in years");
  EXPECT_FALSE(side["age"].contains("Levels"));
  Write("bad.tsv", "id\tage\nS01\t3\n");
  EXPECT_THROW(ReadParticipantsTsv(dir_ / "bad.tsv"), InputError);

  WriteDatasetDescription({"curio", "derivative", "0.1.0", "tables"}, dir_ / "derivatives" / "x");
  const json d = json::parse(Read("derivatives/x/dataset_description.json"));
  EXPECT_EQ(d["BIDSVersion"], kBidsVersion);
  EXPECT_EQ(d["DatasetType"], "derivative");
  EXPECT_EQ(d["GeneratedBy"][0]["Name"], "facestudy");
  EXPECT_EQ(d["GeneratedBy"][0]["Version"], "0.1.0");
}

}  // namespace
}  // namespace facestudy::formats
