#pragma once
// `facestudy links --prolific`: what a lab pastes into Prolific for a protocol served by
// `facestudy serve`: the study URL with Prolific's placeholders, and the completion (and
// screen-out) codes with their links, checked against the protocol's [online] table.

#include <filesystem>
#include <string>
#include <vector>

namespace facestudy::web {

struct ProlificLinks {
  // base_url +
  // "?PROLIFIC_PID={{%PROLIFIC_PID%}}&STUDY_ID={{%STUDY_ID%}}&SESSION_ID={{%SESSION_ID%}}"
  std::string study_url;
  std::string completion_code, completion_url;  // [online] completion_code, Prolific's link
  std::string screen_out_code, screen_out_url;  // [online] screen_out_code ("": none)
  // What would make the study go wrong on Prolific, in words: no fixed completion code,
  // no prolific_study_id, a completion_url that is not Prolific's.
  std::vector<std::string> warnings;
  // The lines to print: the URL, the codes and links, one a line.
  std::vector<std::string> Lines() const;
};

// The links for `protocol` served at `base_url` (CheckBaseUrl's rules). Throws InputError
// for a bad protocol or address, and (the protocol, the [online] line) for a protocol that
// accepts only signed links without a prolific_study_id: it would refuse every Prolific
// participant.
ProlificLinks MakeProlificLinks(const std::filesystem::path& protocol, const std::string& base_url);

}  // namespace facestudy::web
