#pragma once
// `facestudy links` as one call: participant links that cannot be guessed, for a protocol
// whose [online] require_signed_links is set. Each link is the page's address with
// ?participant=ID&sig=SIG: ID "p" + 12 hex digits (48 random bits from the system's
// CSPRNG), SIG the study's signature of ID (SignLink, web_study.h), which the server
// checks when the participant joins.

#include <filesystem>
#include <string>
#include <vector>

namespace facestudy::web {

// The most links one call writes.
inline constexpr int kMaxSignedLinks = 100000;

struct SignedLinksOptions {
  std::filesystem::path protocol;  // the protocol TOML (read for its [online] table)
  std::filesystem::path study;     // the study folder: its web_secret signs (made when absent)
  std::filesystem::path out;       // the CSV to write; empty: <study>/links.csv
  std::string base_url = "http://127.0.0.1:8080/";  // the page's public address
  int count = 0;                                    // links to write, 1 to kMaxSignedLinks
};

struct SignedLink {
  std::string participant;  // "p" + 12 hex digits
  std::string link;         // ParticipantLink(base_url, participant, signature)
};

struct SignedLinksSummary {
  std::vector<SignedLink> links;  // distinct participants, in the CSV's order
  std::filesystem::path out;      // the CSV written
  // "<protocol>: [online] require_signed_links is not set: serve accepts unsigned ids
  // too" when the protocol does not require the links; else none.
  std::vector<std::string> warnings;
  // "wrote <count> signed links to <out>"
  std::string BriefReport() const;
};

// Throws InputError(`base_url`) for an address that does not start with https:// or
// http:// ("must start with https:// or http://"), or that holds a byte at or below a
// space, a quote, '#', an angle bracket, a backslash or DEL.
void CheckBaseUrl(const std::string& base_url);

// `base_url` + "?participant=" + id + "&sig=" + signature, with "&" in place of "?" when
// the address has a query already.
std::string ParticipantLink(const std::string& base_url, const std::string& id,
                            const std::string& signature);

// Reads the protocol, checks base_url and count, makes the study folder ready
// (store::PrepareWritableStudy) and its secret (StudySecret), draws `count` distinct ids
// and writes the CSV `participant,link` (a header row, then one row per link; FormatCsv)
// atomically, readable by its owner only (the links admit participants). Throws
// InputError, with nothing written, for a bad protocol, address, count or study folder.
SignedLinksSummary WriteSignedLinks(const SignedLinksOptions& options);

}  // namespace facestudy::web
