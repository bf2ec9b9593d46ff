#include "runner/web/signed_links.h"

#include <sys/stat.h>

#include <set>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"
#include "runner/protocol/protocol.h"
#include "runner/store/study_folder.h"
#include "runner/web/crypto.h"
#include "runner/web/web_study.h"

namespace facestudy::web {

namespace fs = std::filesystem;

namespace {

// `bytes` written to `path` atomically under umask 077: a file of its owner's alone.
void WriteOwnerOnly(const fs::path& path, const std::string& bytes) {
  const mode_t old = ::umask(077);
  try {
    WriteFileAtomically(path, bytes);
  } catch (...) {
    ::umask(old);
    throw;
  }
  ::umask(old);
}

}  // namespace

std::string SignedLinksSummary::BriefReport() const {
  return "wrote " + std::to_string(links.size()) + " signed links to " + out.string();
}

void CheckBaseUrl(const std::string& url) {
  const std::string field = OptionField("base_url");
  if (url.rfind("https://", 0) != 0 && url.rfind("http://", 0) != 0)
    throw InputError(field, 0, "must start with https:// or http://");
  for (const char c : url)
    if (c <= ' ' || c == '"' || c == '<' || c == '>' || c == '\\' || c == '#' || c == 0x7f)
      throw InputError(field, 0, "holds a space, quote, '#', angle bracket or control byte");
}

std::string ParticipantLink(const std::string& base_url, const std::string& id,
                            const std::string& signature) {
  return base_url + (base_url.find('?') == std::string::npos ? "?" : "&") + "participant=" + id +
         "&sig=" + signature;
}

SignedLinksSummary WriteSignedLinks(const SignedLinksOptions& o) {
  const protocol::Protocol p = protocol::ReadProtocol(o.protocol);
  CheckBaseUrl(o.base_url);
  if (o.count < 1 || o.count > kMaxSignedLinks)
    throw InputError(OptionField("count"), 0, "must be 1 to " + std::to_string(kMaxSignedLinks));
  store::PrepareWritableStudy(o.study);
  const std::string secret = StudySecret(o.study);
  SignedLinksSummary s;
  s.out = o.out.empty() ? o.study / "links.csv" : o.out;
  std::set<std::string> ids;
  std::vector<std::vector<std::string>> rows{{"participant", "link"}};
  while (static_cast<int>(ids.size()) < o.count) {
    const std::string id = "p" + RandomHex(6);  // 48 random bits
    if (!ids.insert(id).second) continue;
    s.links.push_back({id, ParticipantLink(o.base_url, id, SignLink(secret, id))});
    rows.push_back({id, s.links.back().link});
  }
  WriteOwnerOnly(s.out, FormatCsv(rows));
  if (!p.online.require_signed_links)
    s.warnings.push_back(o.protocol.string() +
                         ": [online] require_signed_links is not set: serve accepts unsigned "
                         "ids too");
  return s;
}

}  // namespace facestudy::web
