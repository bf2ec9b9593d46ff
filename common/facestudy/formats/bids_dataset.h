#pragma once
// The files that make a folder a BIDS dataset (BIDS 1.9.0), their one reader and writer:
//   dataset_description.json  Name, BIDSVersion, DatasetType ("raw", or "derivative" for
//                             derivatives/<pipeline>/), GeneratedBy [{Name: facestudy,
//                             Version, Description}]
//   participants.tsv          participant_id (sub-<id>), then one column per
//                             questionnaire item; n/a where a participant gave no answer
//   participants.json         each column's Description, and Levels and Units where it
//                             has them
// The behavioural files of each participant are bids_beh.h's.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace facestudy::formats {

inline constexpr const char* kBidsVersion = "1.9.0";

struct BidsDescription {
  std::string name;                  // Name: the study's
  std::string dataset_type = "raw";  // "raw" or "derivative"
  std::string version;               // GeneratedBy[0].Version: facestudy's
  std::string generated = {};        // GeneratedBy[0].Description: what facestudy made
};

// Writes <dir>/dataset_description.json atomically (2-space indented, '\n' at the end).
void WriteDatasetDescription(const BidsDescription& d, const std::filesystem::path& dir);

struct ParticipantsColumn {
  std::string name, description;
  std::vector<std::pair<std::string, std::string>> levels = {};  // value -> meaning
  std::string units = {};  // Units ("years"); "": none written
};

struct ParticipantsTable {
  std::vector<ParticipantsColumn> columns;       // C, after participant_id
  std::vector<std::string> participants;         // P ids, without "sub-"
  std::vector<std::vector<std::string>> values;  // P x C; "" is written as n/a
};

// Writes <dir>/participants.tsv and participants.json atomically; returns the number of
// files written (2). Values must hold no tab or line break (std::invalid_argument: the
// caller checks what it reads from a store).
int WriteParticipantsTsv(const ParticipantsTable& t, const std::filesystem::path& dir);

// Reads a participants.tsv (columns without descriptions; n/a read as ""). Throws
// InputError(file, line) for a table without participant_id first, or an id without
// "sub-".
ParticipantsTable ReadParticipantsTsv(const std::filesystem::path& path);

}  // namespace facestudy::formats
