#include "runner/store/schema.h"

namespace facestudy::store {

namespace {

const char* kSchema = R"(
CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS study (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS participants (id TEXT PRIMARY KEY, created TEXT NOT NULL DEFAULT (datetime('now')),
  finished INTEGER NOT NULL DEFAULT 0, external_id TEXT);
CREATE TABLE IF NOT EXISTS sessions (id INTEGER PRIMARY KEY AUTOINCREMENT, participant TEXT NOT NULL REFERENCES participants(id),
  started TEXT NOT NULL DEFAULT (datetime('now')), ended TEXT, machine TEXT, driver TEXT, measured_refresh_hz REAL,
  timing_mode TEXT, program_version TEXT, timestamp_source TEXT, pair_width_deg REAL, scheduling TEXT, back_buffer TEXT, timing_policy TEXT, client TEXT,
  audio TEXT);
CREATE TABLE IF NOT EXISTS planned_trials (participant TEXT NOT NULL REFERENCES participants(id), trial INTEGER NOT NULL,
  block INTEGER NOT NULL, expression TEXT NOT NULL, a_left INTEGER NOT NULL, repeat_of INTEGER,
  condition_a TEXT NOT NULL DEFAULT 'A', condition_b TEXT NOT NULL DEFAULT 'B', catch_kind TEXT NOT NULL DEFAULT '',
  PRIMARY KEY (participant, trial));
CREATE TABLE IF NOT EXISTS responses (participant TEXT NOT NULL, trial INTEGER NOT NULL, session INTEGER NOT NULL REFERENCES sessions(id),
  response_left INTEGER NOT NULL, chose_a INTEGER NOT NULL, rt_s REAL NOT NULL, recorded TEXT NOT NULL DEFAULT (datetime('now')),
  PRIMARY KEY (participant, trial), FOREIGN KEY (participant, trial) REFERENCES planned_trials(participant, trial));
CREATE TABLE IF NOT EXISTS frame_timing (participant TEXT NOT NULL, trial INTEGER NOT NULL, refreshes_shown INTEGER NOT NULL,
  refreshes_dropped INTEGER NOT NULL, work_ms_median REAL, work_ms_max REAL, interval_ms_max REAL,
  decoder_underruns INTEGER, work_ms_median_new_frame REAL, focus_lost INTEGER, audio_offset_ms REAL,
  PRIMARY KEY (participant, trial));
CREATE TABLE IF NOT EXISTS answers (participant TEXT NOT NULL, item TEXT NOT NULL, value TEXT NOT NULL, PRIMARY KEY (participant, item));
CREATE TABLE IF NOT EXISTS question_responses (participant TEXT NOT NULL, trial INTEGER NOT NULL, question TEXT NOT NULL,
  response_left INTEGER NOT NULL, chose_a INTEGER NOT NULL, rt_s REAL NOT NULL, PRIMARY KEY (participant, trial, question),
  FOREIGN KEY (participant, trial) REFERENCES responses(participant, trial));
CREATE TABLE IF NOT EXISTS online_participants (participant TEXT PRIMARY KEY REFERENCES participants(id),
  cell INTEGER, consented TEXT, device_checked TEXT, device_passed INTEGER, device_check TEXT);
CREATE TABLE IF NOT EXISTS ratings (participant TEXT NOT NULL, trial INTEGER NOT NULL, question TEXT NOT NULL,
  value REAL NOT NULL, first_move_s REAL, submit_s REAL, plays INTEGER, watched REAL, condition TEXT,
  position INTEGER NOT NULL DEFAULT 0, PRIMARY KEY (participant, trial, question, position),
  FOREIGN KEY (participant, trial) REFERENCES responses(participant, trial));
)";

// Schema 1 -> 2: the columns schema 2 added, on a database written by an older program.
const char* kMigrate1To2 = R"(
ALTER TABLE sessions ADD COLUMN timestamp_source TEXT;
ALTER TABLE sessions ADD COLUMN pair_width_deg REAL;
ALTER TABLE sessions ADD COLUMN scheduling TEXT;
ALTER TABLE planned_trials ADD COLUMN repeat_of INTEGER;
ALTER TABLE frame_timing ADD COLUMN work_ms_median REAL;
ALTER TABLE frame_timing ADD COLUMN work_ms_max REAL;
ALTER TABLE frame_timing ADD COLUMN interval_ms_max REAL;
ALTER TABLE frame_timing ADD COLUMN decoder_underruns INTEGER;
UPDATE schema_version SET version = 2;
)";

// Schema 2 -> 3.
const char* kMigrate2To3 = R"(
ALTER TABLE sessions ADD COLUMN back_buffer TEXT;
ALTER TABLE frame_timing ADD COLUMN work_ms_median_new_frame REAL;
UPDATE schema_version SET version = 3;
)";

// Schema 3 -> 4.
const char* kMigrate3To4 = R"(
ALTER TABLE sessions ADD COLUMN timing_policy TEXT;
ALTER TABLE frame_timing RENAME COLUMN frames_shown TO refreshes_shown;
ALTER TABLE frame_timing RENAME COLUMN frames_dropped TO refreshes_dropped;
UPDATE schema_version SET version = 4;
)";

// Schema 4 -> 5: browser sessions (facestudy serve).
const char* kMigrate4To5 = R"(
ALTER TABLE participants ADD COLUMN external_id TEXT;
ALTER TABLE sessions ADD COLUMN client TEXT;
ALTER TABLE frame_timing ADD COLUMN focus_lost INTEGER;
UPDATE schema_version SET version = 5;
)";

// Schema 5 -> 6: designs of any number of conditions; every earlier trial was A against B.
const char* kMigrate5To6 = R"(
ALTER TABLE planned_trials ADD COLUMN condition_a TEXT NOT NULL DEFAULT 'A';
ALTER TABLE planned_trials ADD COLUMN condition_b TEXT NOT NULL DEFAULT 'B';
UPDATE schema_version SET version = 6;
)";

// Schema 6 -> 7: several questions per trial; the answers to the questions after the first
// (the first stays in responses). An older store has none: it reads as one question. And
// catch trials: planned_trials.catch_kind ('' for every earlier trial, none a catch trial).
const char* kMigrate6To7 = R"(
ALTER TABLE planned_trials ADD COLUMN catch_kind TEXT NOT NULL DEFAULT '';
CREATE TABLE IF NOT EXISTS question_responses (participant TEXT NOT NULL, trial INTEGER NOT NULL, question TEXT NOT NULL,
  response_left INTEGER NOT NULL, chose_a INTEGER NOT NULL, rt_s REAL NOT NULL, PRIMARY KEY (participant, trial, question),
  FOREIGN KEY (participant, trial) REFERENCES responses(participant, trial));
UPDATE schema_version SET version = 7;
)";

// Schema 7 -> 8: sound. frame_timing.audio_offset_ms (the sound's first sample at the
// output minus frame 0's presentation, ms; NULL: the trial played no sound, as every
// earlier one) and sessions.audio (the sound device or the page's audio context; NULL:
// a session without sound).
const char* kMigrate7To8 = R"(
ALTER TABLE frame_timing ADD COLUMN audio_offset_ms REAL;
ALTER TABLE sessions ADD COLUMN audio TEXT;
UPDATE schema_version SET version = 8;
)";

// Schema 8 -> 9: browser sessions as an online study runs them. online_participants: the
// counterbalancing cell given (NULL: none), when consent was given (NULL: not asked or not
// yet), the device check's time, verdict (1 passed, 0 turned away) and findings (JSON);
// ratings: a rating design's answers, one row per trial and question (the value on the
// question's scale, s from the rating's onset to its first move and to its submit, the
// clip's plays and the share of it watched).
const char* kMigrate8To9 = R"(
CREATE TABLE IF NOT EXISTS online_participants (participant TEXT PRIMARY KEY REFERENCES participants(id),
  cell INTEGER, consented TEXT, device_checked TEXT, device_passed INTEGER, device_check TEXT);
CREATE TABLE IF NOT EXISTS ratings (participant TEXT NOT NULL, trial INTEGER NOT NULL, question TEXT NOT NULL,
  value REAL NOT NULL, first_move_s REAL, submit_s REAL, plays INTEGER, watched REAL,
  PRIMARY KEY (participant, trial, question), FOREIGN KEY (participant, trial) REFERENCES responses(participant, trial));
UPDATE schema_version SET version = 9;
)";

// Schema 9 -> 10: a MUSHRA trial rates several clips: a rating row names its clip's
// condition and its place in the order shown (position; 0 for a one-clip trial, whose
// condition is the trial's), so the ratings table is made anew with the position in its key.
const char* kMigrate9To10 = R"(
CREATE TABLE ratings_10 (participant TEXT NOT NULL, trial INTEGER NOT NULL, question TEXT NOT NULL,
  value REAL NOT NULL, first_move_s REAL, submit_s REAL, plays INTEGER, watched REAL, condition TEXT,
  position INTEGER NOT NULL DEFAULT 0, PRIMARY KEY (participant, trial, question, position),
  FOREIGN KEY (participant, trial) REFERENCES responses(participant, trial));
INSERT INTO ratings_10 (participant, trial, question, value, first_move_s, submit_s, plays, watched)
  SELECT participant, trial, question, value, first_move_s, submit_s, plays, watched FROM ratings;
DROP TABLE ratings;
ALTER TABLE ratings_10 RENAME TO ratings;
UPDATE schema_version SET version = 10;
)";
}  // namespace

const char* SchemaSql() {
  return kSchema;
}

const std::vector<SchemaMigration>& SchemaMigrations() {
  static const std::vector<SchemaMigration> steps{
      {2, kMigrate1To2}, {3, kMigrate2To3}, {4, kMigrate3To4},
      {5, kMigrate4To5}, {6, kMigrate5To6}, {7, kMigrate6To7},
      {8, kMigrate7To8}, {9, kMigrate8To9}, {10, kMigrate9To10}};
  return steps;
}

const std::vector<StoredTable>& StoredTables() {
  static const std::vector<StoredTable> tables{
      {"schema_version", "version"},
      {"study", "key, value"},
      {"participants", "id, created, finished"},
      {"sessions",
       "id, participant, started, ended, machine, driver, measured_refresh_hz, timing_mode, "
       "program_version"},
      {"planned_trials", "participant, trial, block, expression, a_left"},
      {"responses", "participant, trial, session, response_left, chose_a, rt_s, recorded"},
      {"frame_timing", "participant, trial"},
      {"answers", "participant, item, value"}};
  return tables;
}

const std::vector<AddedTable>& AddedTables() {
  static const std::vector<AddedTable> tables{
      {{"question_responses", "participant, trial, question, response_left, chose_a, rt_s"}, 7},
      {{"online_participants", "participant, cell, consented, device_checked, device_passed"}, 9},
      {{"ratings", "participant, trial, question, value"}, 9},
      {{"ratings", "participant, trial, question, value, condition, position"}, 10}};
  return tables;
}

}  // namespace facestudy::store
