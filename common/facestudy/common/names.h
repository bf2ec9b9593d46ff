#pragma once
// Names and ids are data, never paths. Everything that comes from a user or a file and
// ends up in a file name, or is stored as a key of the study, passes one of these checks
// first, and every output path made from one is built with Under().
//
// - Ids (participant ids, study names): 1 to 64 letters and digits, A-Z a-z 0-9. They
//   name BIDS files (sub-<id>_task-<name>_beh.tsv), whose labels allow nothing else,
//   and Prolific, SONA and MTurk ids fit.
// - Labels (expression names, questionnaire item ids): 1 to 64 printable characters, no
//   control bytes, no '/' or '\', not "." or "..", no leading or trailing space.

#include <filesystem>
#include <string>
#include <string_view>

namespace facestudy {

inline constexpr size_t kMaxIdLength = 64;

// True when `value` is a valid id / label by the rules above.
bool IsValidId(std::string_view value);
bool IsValidLabel(std::string_view value);

// Throw InputError(source, line, "<what> '<value>' must be ...") when `value` is not a
// valid id / label. `what` names the role ("participant id", "study name").
void CheckId(std::string_view value, const std::string& what, const std::string& source,
             int line = 0);
void CheckLabel(std::string_view value, const std::string& what, const std::string& source,
                int line = 0);

// `value` for a message: control bytes, DEL and invalid bytes written as \xNN, cut to
// 80 characters with "..." after.
std::string Printable(std::string_view value);

// `folder` / `relative`, after checking that `relative` is a relative path that stays
// inside `folder`: not absolute, no ".." component, no control bytes, not empty. Throws
// InputError(source, 0, ...) naming `what` otherwise. Reads nothing from the disk.
std::filesystem::path Under(const std::filesystem::path& folder, std::string_view relative,
                            const std::string& what, const std::string& source);

}  // namespace facestudy
