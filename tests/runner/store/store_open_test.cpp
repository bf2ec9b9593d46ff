// The store opens defensively: a damaged, empty or foreign file is refused by name and
// left exactly as it was; readers never write; ids never become paths.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "runner/store/opened_study.h"
#include "runner/store/record_study.h"
#include "runner/store/study_store.h"
#include "tests/temp_dir.h"

namespace facestudy {
namespace {
namespace fs = std::filesystem;

class StoreOpen : public test::TempDir {
 protected:
  void SetUp() override {
    TempDir::SetUp();
    db_ = dir_ / "study.sqlite";
  }
  static std::string Bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  // The message of opening the store with `access`; "" when it opens.
  std::string Refusal(store::Access access) const {
    try {
      store::StudyStore s(dir_, access);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), db_.string());
      return e.what();
    }
    return "";
  }
  // A study with one participant and its plan, closed (the WAL checkpointed).
  void MakeStudy() const {
    store::StudyStore s(dir_);
    s.SetStudyValue("name", "t");
    s.SavePlan("P01", {{1, 1, "Happy", true, 0}, {2, 1, "Sad", false, 0}});
  }
  fs::path db_;
};

TEST_F(StoreOpen, AReaderRefusesAnEmptyFileAndLeavesItEmpty) {
  std::ofstream(db_, std::ios::binary).close();
  EXPECT_NE(Refusal(store::Access::kRead).find("is empty (0 bytes)"), std::string::npos);
  EXPECT_EQ(fs::file_size(db_), 0u);
  EXPECT_FALSE(fs::exists(db_.string() + "-wal"));
}

// study.sqlite that is a folder or a named pipe: said so (fopen of a pipe would block
// for ever, and a folder has no "SQLite 3 header"), by readers and writers alike.
TEST_F(StoreOpen, AFolderOrANamedPipeAsTheDatabaseIsCalledWhatItIs) {
  fs::create_directories(db_);
  for (store::Access a : {store::Access::kRead, store::Access::kWrite})
    EXPECT_NE(Refusal(a).find("study.sqlite: is a folder, not a regular file"), std::string::npos);
  fs::remove(db_);
  ASSERT_EQ(::mkfifo(db_.c_str(), 0600), 0);
  for (store::Access a : {store::Access::kRead, store::Access::kWrite})
    EXPECT_NE(Refusal(a).find("study.sqlite: is a named pipe, not a regular file"),
              std::string::npos);
  // The database file given where its folder belongs.
  fs::remove(db_);
  MakeStudy();
  for (store::Access a : {store::Access::kRead, store::Access::kWrite}) {
    try {
      store::StudyStore s(db_, a);
      ADD_FAILURE() << "a file opened as a study folder";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), db_.string());
      EXPECT_NE(std::string(e.what()).find("is a file, not a study folder"), std::string::npos);
    }
  }
}

TEST_F(StoreOpen, AReaderRefusesAMissingFileAndCreatesNothing) {
  EXPECT_NE(Refusal(store::Access::kRead).find("does not exist"), std::string::npos);
  EXPECT_FALSE(fs::exists(db_));
}

TEST_F(StoreOpen, AForeignDatabaseIsRefusedAndNotGivenASchema) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(db_.c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "CREATE TABLE photos (id INTEGER); INSERT INTO photos VALUES (1);", nullptr,
               nullptr, nullptr);
  sqlite3_close(db);
  const std::string before = Bytes(db_);
  EXPECT_NE(Refusal(store::Access::kWrite).find("of another program"), std::string::npos);
  EXPECT_NE(Refusal(store::Access::kRead).find("of another program"), std::string::npos);
  EXPECT_EQ(Bytes(db_), before);
}

TEST_F(StoreOpen, ADamagedPageIsRefusedBeforeAnythingIsWritten) {
  MakeStudy();
  std::string bytes = Bytes(db_);
  ASSERT_GT(bytes.size(), 3 * 4096u);
  // Page 2 (a b-tree page of a table): scribble over its header and cells.
  for (size_t i = 4096; i < 4096 + 600; ++i) bytes[i] = static_cast<char>(0xA5);
  std::ofstream(db_, std::ios::binary | std::ios::trunc) << bytes;
  for (store::Access a : {store::Access::kWrite, store::Access::kRead}) {
    const std::string why = Refusal(a);
    EXPECT_NE(why.find("is damaged"), std::string::npos) << why;
    EXPECT_NE(why.find("restore study.sqlite from a copy"), std::string::npos) << why;
  }
  EXPECT_EQ(Bytes(db_), bytes);  // not one byte written
}

TEST_F(StoreOpen, AReaderLeavesTheFileAsItWas) {
  MakeStudy();
  const std::string before = Bytes(db_);
  {
    const store::StudyStore s(dir_, store::Access::kRead);
    EXPECT_EQ(s.Participants(), std::vector<std::string>{"P01"});
    EXPECT_EQ(s.StudyValue("name"), "t");
  }
  EXPECT_EQ(Bytes(db_), before);
}

// Values no writer stores, a response to a trial never planned, a table dropped: each
// refused as damaged by readers (export, analyze) and writers (simulate, run) alike,
// naming the database, the table and the row, and the file left as it was.
TEST_F(StoreOpen, DamagedTablesAndRowsAreRefusedNamingTableAndRow) {
  const struct {
    const char* sql;
    const char* place;
    const char* problem;
  } cases[] = {
      {"UPDATE responses SET chose_a = 7", "table responses, row 1 (participant 'P01', trial 1)",
       "chose_a is 7, not 0 or 1"},
      {"UPDATE responses SET rt_s = -1", "table responses, row 1", "rt_s is -1.0"},
      {"UPDATE responses SET rt_s = 'abc'", "table responses, row 1", "rt_s is 'abc'"},
      {"UPDATE responses SET rt_s = 9e999", "table responses, row 1", "rt_s is Inf"},
      {"UPDATE responses SET response_left = 2", "table responses, row 1", "response_left is 2"},
      {"UPDATE planned_trials SET a_left = -1 WHERE trial = 2", "table planned_trials, row 2",
       "a_left is -1"},
      {"UPDATE planned_trials SET block = 'x' WHERE trial = 2", "table planned_trials, row 2",
       "block is 'x'"},
      {"DELETE FROM planned_trials WHERE trial = 1", "table responses, row 1 (participant 'P01'",
       "answers a trial that is not planned"},
      {"DROP TABLE responses", "table responses", "is missing"},
      {"ALTER TABLE responses DROP COLUMN recorded", "table responses", "no such column: recorded"},
      // The answers to a trial's further questions (schema 7).
      {"INSERT INTO question_responses VALUES ('P01', 1, 'lipsync', 1, 7, 0.5)",
       "table question_responses, row 1 (participant 'P01', trial 1)", "chose_a is 7, not 0 or 1"},
      {"INSERT INTO question_responses VALUES ('P01', 1, 'lipsync', 3, 1, 0.5)",
       "table question_responses, row 1", "response_left is 3, not 0 or 1"},
      {"INSERT INTO question_responses VALUES ('P01', 1, 'lipsync', 1, 1, -2)",
       "table question_responses, row 1", "rt_s is -2"},
      {"INSERT INTO question_responses VALUES ('P01', 1, '', 1, 1, 0.5)",
       "table question_responses, row 1", "question is '', not a question id"},
      {"INSERT INTO question_responses VALUES ('P01', 2, 'lipsync', 1, 1, 0.5)",
       "table question_responses, row 1 (participant 'P01', trial 2)",
       "a trial that has no response"},
      {"DROP TABLE question_responses", "table question_responses", "is missing"},
  };
  for (const auto& c : cases) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    {
      store::StudyStore s(dir_);
      s.SavePlan("P01", {{1, 1, "Happy", true, 0}, {2, 1, "Sad", false, 0}});
      store::TrialRecord t;
      t.participant = "P01", t.trial = 1, t.chose_a = 1, t.response_left = true, t.rt_s = 0.8;
      s.RecordTrial(s.StartSession("P01", {}), t);
    }
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(db_.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, c.sql, nullptr, nullptr, nullptr), SQLITE_OK) << c.sql;
    sqlite3_exec(db, "PRAGMA journal_mode=DELETE", nullptr, nullptr, nullptr);
    sqlite3_close(db);
    const std::string before = Bytes(db_);
    for (store::Access a : {store::Access::kRead, store::Access::kWrite}) {
      const std::string why = Refusal(a);
      EXPECT_NE(why.find(db_.string() + ": " + c.place), std::string::npos) << c.sql << ": " << why;
      EXPECT_NE(why.find(c.problem), std::string::npos) << c.sql << ": " << why;
      EXPECT_NE(why.find("damaged"), std::string::npos) << c.sql << ": " << why;
    }
    EXPECT_EQ(Bytes(db_), before) << c.sql;
  }
}

// `run` checks the study's protocol before it opens the window, through a reader, and
// writes the study rows only after the display passed: the check writes nothing.
TEST_F(StoreOpen, TheProtocolCheckReadsOnlyAndRefusesAnotherSeed) {
  protocol::Protocol p;
  p.file = dir_ / "p.toml", p.stimuli = dir_ / "set", p.name = "t", p.seed = 3;
  {
    store::StudyStore s(dir_);
    store::RecordStudy(s, p);
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(db_.c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "PRAGMA journal_mode=DELETE", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  const std::string before = Bytes(db_);
  {
    const store::StudyStore reader(dir_, store::Access::kRead);
    protocol::Protocol moved = p;
    moved.file = dir_ / "elsewhere" / "p.toml";  // RecordStudy would rewrite the path
    EXPECT_NO_THROW(store::CheckStudyProtocol(reader, moved));
    protocol::Protocol other = p;
    other.seed = 4;
    try {
      store::CheckStudyProtocol(reader, other);
      ADD_FAILURE() << "another seed accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("seed 3"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(Bytes(db_), before);
  EXPECT_FALSE(fs::exists(db_.string() + "-wal"));
}

// A writing command's study: one it created is gone again when the command fails or
// stores nobody; an empty file it gave a schema is empty again; a made study is kept.
TEST_F(StoreOpen, AStudyTheCommandCreatedIsPutBackWhenItFails) {
  const fs::path deep = dir_ / "a" / "b" / "study";
  const std::vector<schedule::PlannedTrial> plan = {{1, 1, "Happy", true, 0}};
  try {
    store::OpenedStudy o(deep);
    o.store().SavePlan("P01", plan);
    throw std::runtime_error("the session failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(dir_ / "a"));
  { store::OpenedStudy o(deep); }  // nobody stored
  EXPECT_FALSE(fs::exists(dir_ / "a"));
  std::ofstream(db_, std::ios::binary).close();
  { store::OpenedStudy o(dir_); }
  EXPECT_EQ(fs::file_size(db_), 0u);
  EXPECT_FALSE(fs::exists(db_.string() + "-wal"));
  {
    store::OpenedStudy o(deep);
    o.store().SavePlan("P01", plan);
  }
  EXPECT_TRUE(fs::exists(deep / "study.sqlite"));
  // A study that existed keeps what it held when a later command fails.
  try {
    store::OpenedStudy o(deep);
    o.store().SavePlan("P02", plan);
    throw std::runtime_error("the session failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(store::StudyStore(deep, store::Access::kRead).Participants().size(), 2u);
  // A person's session (keep_answers) that fails after an answer keeps its new study.
  const fs::path kept = dir_ / "kept";
  try {
    store::OpenedStudy o(kept, /*keep_answers=*/true);
    o.store().SavePlan("P01", plan);
    store::TrialRecord t;
    t.participant = "P01", t.expression = "Happy", t.block = 1, t.trial = 1, t.a_left = true;
    t.response_left = true, t.chose_a = 1, t.rt_s = 0.9;
    o.store().RecordTrial(o.store().StartSession("P01", {}), t);
    throw std::runtime_error("the disk filled after the first answer");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(store::StudyStore(kept, store::Access::kRead).ResponseCount(), 1);
}

// A full disk (a small tmpfs; root only, else skipped): a new study leaves nothing, an
// existing one stays intact with every participant committed before the disk filled.
TEST_F(StoreOpen, AFullDiskLeavesNoNewStudyAndAnExistingOneIntact) {
  const fs::path disk = dir_ / "disk";
  fs::create_directories(disk);
  if (::geteuid() != 0 ||
      std::system(
          ("mount -t tmpfs -o size=200k tmpfs " + disk.string() + " 2>/dev/null").c_str()) != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs (needs root): full disk not tested";
  struct Unmount {
    std::string dir;
    ~Unmount() { EXPECT_EQ(std::system(("umount " + dir).c_str()), 0); }
  } unmount{disk.string()};
  std::vector<schedule::PlannedTrial> plan;
  for (int i = 1; i <= 40; ++i) plan.push_back({i, 1 + i % 2, "Happy", i % 3 == 0, 0});
  auto fill = [&](const fs::path& study, int first) {
    int stored = 0;
    try {
      store::OpenedStudy o(study);
      for (int i = first; i < first + 100000; ++i, ++stored)
        o.store().SavePlan("P" + std::to_string(i), plan);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("full"), std::string::npos) << e.what();
      return stored;
    }
    ADD_FAILURE() << "the disk never filled";
    return stored;
  };
  const int stored = fill(disk / "new", 0);
  EXPECT_GT(stored, 0);
  EXPECT_FALSE(fs::exists(disk / "new"));
  {
    store::OpenedStudy o(disk / "old");
    o.store().SavePlan("K1", plan);
  }
  fill(disk / "old", 1);
  {
    const store::StudyStore s(disk / "old", store::Access::kRead);  // quick_check included
    const std::vector<std::string> ids = s.Participants();
    EXPECT_NE(std::find(ids.begin(), ids.end(), "K1"), ids.end());
  }
}

TEST_F(StoreOpen, AnIdThatIsAPathIsRefused) {
  store::StudyStore s(dir_);
  for (const char* id : {"../../tmp/x/PID", "P 01", "", "P01\n", "a/b", "..", "P-01"})
    EXPECT_THROW(s.SavePlan(id, {{1, 1, "Happy", true, 0}}), InputError) << id;
  EXPECT_TRUE(s.Participants().empty());
}

TEST(Names, IdsAndLabelsAndPaths) {
  EXPECT_TRUE(IsValidId("P01"));
  EXPECT_TRUE(IsValidId("5f3c9a7be4b0a1c2d3e4f567"));  // a Prolific PID
  EXPECT_FALSE(IsValidId(std::string(65, 'a')));
  EXPECT_TRUE(IsValidLabel("Agreement Yes"));
  for (const char* bad : {"", ".", "..", "a/b", "a\\b", " x", "x ", "a\tb"})
    EXPECT_FALSE(IsValidLabel(bad)) << bad;
  EXPECT_EQ(Under("set", "happy_A.mp4", "movie", "m.json"), fs::path("set/happy_A.mp4"));
  EXPECT_THROW(Under("set", "../x.mp4", "movie", "m.json"), InputError);
  EXPECT_THROW(Under("set", "a/../../x.mp4", "movie", "m.json"), InputError);
  EXPECT_THROW(Under("set", "/etc/passwd", "movie", "m.json"), InputError);
  EXPECT_EQ(Printable(std::string("a\0b\n", 4)), "a\\x00b\\x0a");
  const InputError e("f.c3d", 0, std::string("name 'A\0\nB'", 11));
  EXPECT_EQ(std::string(e.what()), "f.c3d: name 'A\\x00\\x0aB'");
}

}  // namespace
}  // namespace facestudy
