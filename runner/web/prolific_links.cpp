#include "runner/web/prolific_links.h"

#include "facestudy/common/input_error.h"
#include "runner/protocol/protocol.h"
#include "runner/web/signed_links.h"

namespace facestudy::web {

namespace {

std::string CompletionLink(const std::string& code) {
  return "https://app.prolific.com/submissions/complete?cc=" + code;
}

}  // namespace

std::vector<std::string> ProlificLinks::Lines() const {
  std::vector<std::string> lines = {"study URL:        " + study_url};
  if (!completion_code.empty())
    lines.push_back("completion code:  " + completion_code + "  (" + completion_url + ")");
  if (!screen_out_code.empty())
    lines.push_back("screen-out code:  " + screen_out_code + "  (" + screen_out_url + ")");
  return lines;
}

ProlificLinks MakeProlificLinks(const std::filesystem::path& protocol,
                                const std::string& base_url) {
  CheckBaseUrl(base_url);
  const protocol::Protocol p = protocol::ReadProtocol(protocol);
  const protocol::OnlineOptions& o = p.online;
  if (o.require_signed_links && o.prolific_study_id.empty())
    throw InputError(protocol.string(), 0,
                     "[online] require_signed_links is set without prolific_study_id: serve "
                     "would refuse every Prolific participant (set prolific_study_id to the "
                     "study's id on Prolific)");
  ProlificLinks l;
  l.study_url =
      base_url + (base_url.find('?') == std::string::npos ? "?" : "&") +
      "PROLIFIC_PID={{%PROLIFIC_PID%}}&STUDY_ID={{%STUDY_ID%}}&SESSION_ID={{%SESSION_ID%}}";
  l.completion_code = o.completion_code;
  if (!l.completion_code.empty()) l.completion_url = CompletionLink(l.completion_code);
  l.screen_out_code = o.screen_out_code;
  if (!l.screen_out_code.empty()) l.screen_out_url = CompletionLink(l.screen_out_code);
  const std::string where = protocol.string() + ": [online] ";
  if (o.completion_code.empty())
    l.warnings.push_back(where +
                         "completion_code is not set: each participant gets a code of their "
                         "own, which Prolific cannot check (it takes one code per study)");
  if (o.prolific_study_id.empty())
    l.warnings.push_back(where +
                         "prolific_study_id is not set: a link copied into another Prolific "
                         "study would be let in");
  if (!o.completion_url.empty() && o.completion_url.rfind("https://app.prolific.com/", 0) != 0)
    l.warnings.push_back(where + "completion_url " + o.completion_url +
                         " is not Prolific's: finished participants will not be sent back");
  if (o.screen_out_code.empty())
    l.warnings.push_back(where +
                         "screen_out_code is not set: a participant the device check turns "
                         "away gets no code to return with");
  return l;
}

}  // namespace facestudy::web
