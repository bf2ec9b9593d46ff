// Schema 8, sound: each trial's audio offset (the sound's first sample at the output minus
// frame 0's presentation, ms) and each session's sound output go in and come out; a
// trial without sound stores NULL and reads NaN; a schema-7 store (before sound) reads as
// silent trials and sessions, unchanged on disk, and a writer migrates it.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "runner/store/study_store.h"
#include "tests/runner/temp_dir.h"

namespace facestudy {
namespace {
namespace fs = std::filesystem;

using SoundStoreTest = test::TempDir;

// The text of `sql`'s first row and column in the file at `db_path` ("NULL" for NULL).
std::string Query(const fs::path& db_path, const char* sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open(db_path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* q = nullptr;
  sqlite3_prepare_v2(db, sql, -1, &q, nullptr);
  std::string out = "no row";
  if (sqlite3_step(q) == SQLITE_ROW)
    out = sqlite3_column_type(q, 0) == SQLITE_NULL
              ? "NULL"
              : reinterpret_cast<const char*>(sqlite3_column_text(q, 0));
  sqlite3_finalize(q);
  sqlite3_close(db);
  return out;
}

TEST_F(SoundStoreTest, AnOffsetAndASessionsSoundOutputRoundTrip) {
  {
    store::StudyStore s(dir_);
    s.SavePlan("P01", {{1, 1, "A1", true, 0}, {2, 1, "A2", false, 0}, {3, 1, "A3", true, 0}});
    store::SessionInfo info{"lab", "Mesa", "vsync", "0.1.0", 60};
    info.audio = R"({"host_api":"ALSA","device":"null","rate":48000})";
    const long long session = s.StartSession("P01", info);
    store::TrialRecord late{"P01", "A1", 1, 1, true, true, 1, 0.8, 90, 0};
    late.timing.audio_offset_ms = 1.375;  // the sound 1.375 ms after frame 0
    s.RecordTrial(session, late);
    store::TrialRecord early{"P01", "A2", 1, 2, false, true, 0, 0.6, 90, 0};
    early.timing.audio_offset_ms = -0.5;
    s.RecordTrial(session, early);
    s.RecordTrial(session, {"P01", "A3", 1, 3, true, false, 0, 0.7, 90, 0});  // silent
    s.StartSession("P01", {"lab", "Mesa", "vsync", "0.1.0", 60});             // no sound
  }
  const store::StudyStore s(dir_, store::Access::kRead);
  const auto trials = s.Trials();
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_DOUBLE_EQ(trials[0].timing.audio_offset_ms, 1.375);
  EXPECT_DOUBLE_EQ(trials[1].timing.audio_offset_ms, -0.5);
  EXPECT_TRUE(std::isnan(trials[2].timing.audio_offset_ms));
  const auto sessions = s.Sessions();
  ASSERT_EQ(sessions.size(), 2u);
  EXPECT_EQ(sessions[0].info.audio, R"({"host_api":"ALSA","device":"null","rate":48000})");
  EXPECT_EQ(sessions[1].info.audio, "");
  // No sound is NULL in the file, not 0 (0 would be a sound exactly on time).
  const fs::path file = dir_ / "study.sqlite";
  EXPECT_EQ(Query(file, "SELECT audio_offset_ms FROM frame_timing WHERE trial = 3"), "NULL");
  EXPECT_EQ(Query(file, "SELECT audio FROM sessions WHERE id = 2"), "NULL");
  EXPECT_EQ(Query(file, "SELECT version FROM schema_version"),
            std::to_string(store::kSchemaVersion));
}

TEST_F(SoundStoreTest, ASchemaSevenStoreReadsAsSilentAndMigrates) {
  {
    store::StudyStore s(dir_);
    s.SavePlan("P01", {{1, 1, "A1", true, 0}, {2, 1, "A2", false, 0}});
    const long long session = s.StartSession("P01", {"lab", "Mesa", "vsync", "0.1.0", 60});
    s.RecordTrial(session, {"P01", "A1", 1, 1, true, true, 1, 0.8, 90, 0});
  }
  const fs::path file = dir_ / "study.sqlite";
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db,
                           "ALTER TABLE frame_timing DROP COLUMN audio_offset_ms; ALTER TABLE "
                           "sessions DROP COLUMN audio; UPDATE schema_version SET version = 7; "
                           "PRAGMA journal_mode=DELETE;",
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
  }
  auto bytes = [&] {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string before = bytes();
  {
    const store::StudyStore reader(dir_, store::Access::kRead);
    const auto trials = reader.Trials();
    ASSERT_EQ(trials.size(), 1u);
    EXPECT_TRUE(std::isnan(trials[0].timing.audio_offset_ms));
    EXPECT_EQ(reader.Sessions().at(0).info.audio, "");
  }
  EXPECT_EQ(bytes(), before);  // upgraded in memory only
  {
    store::StudyStore s(dir_);
    EXPECT_TRUE(std::isnan(s.Trials()[0].timing.audio_offset_ms));
    store::SessionInfo info{"lab", "Mesa", "vsync", "0.1.0", 60};
    info.audio = "ALSA: null";
    store::TrialRecord r{"P01", "A2", 1, 2, false, false, 1, 0.6, 90, 0};
    r.timing.audio_offset_ms = 0.25;
    s.RecordTrial(s.StartSession("P01", info), r);
  }
  EXPECT_EQ(Query(file, "SELECT version FROM schema_version"),
            std::to_string(store::kSchemaVersion));
  const store::StudyStore s(dir_, store::Access::kRead);
  const auto trials = s.Trials();
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_TRUE(std::isnan(trials[0].timing.audio_offset_ms));
  EXPECT_DOUBLE_EQ(trials[1].timing.audio_offset_ms, 0.25);
  EXPECT_EQ(s.Sessions().at(1).info.audio, "ALSA: null");
}

}  // namespace
}  // namespace facestudy
