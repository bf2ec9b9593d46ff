#pragma once
// The study's Prolific ids, kept apart from its pseudonymised data: <study>/prolific_ids.csv
// (mode 0600, never exported), one row per participant who came by a Prolific link
// (participant = the pseudonym the store and every export use, prolific_pid, study_id,
// session_id, joined: UTC "YYYY-MM-DD HH:MM:SS"). What a lab needs to approve submissions
// (`facestudy approvals`) and nothing else reads it.

#include <filesystem>
#include <map>
#include <string>

namespace facestudy::web {

inline constexpr const char* kProlificIdsFile = "prolific_ids.csv";

struct ProlificId {
  std::string prolific_pid, study_id, session_id, joined;
};

// The file's rows by pseudonym; empty when the file does not exist. Throws InputError
// (file, line, problem) for a file that is not such a table (missing columns, say).
std::map<std::string, ProlificId> ReadProlificIds(const std::filesystem::path& study);

// Writes `ids` as <study>/prolific_ids.csv: to a temporary file made with mode 0600, then
// renamed over the old one (a reader sees the old table or the new, never a part). Throws
// InputError naming the file when it cannot be written.
void WriteProlificIds(const std::filesystem::path& study,
                      const std::map<std::string, ProlificId>& ids);

}  // namespace facestudy::web
