// facestudy links: participant links that cannot be guessed, for a protocol whose
// [online] require_signed_links is set.
#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"
#include "cmd/commands.h"
#include "runner/protocol/protocol.h"
#include "runner/store/study_folder.h"
#include "runner/web/crypto.h"
#include "runner/web/web_study.h"

namespace facestudy::cli {

namespace fs = std::filesystem;

namespace {

// `base` with ?participant=ID&sig=SIG (or &... when it has a query already).
std::string Link(const std::string& base, const std::string& id, const std::string& sig) {
  return base + (base.find('?') == std::string::npos ? "?" : "&") + "participant=" + id +
         "&sig=" + sig;
}

void CheckBaseUrl(const std::string& url) {
  if (url.rfind("https://", 0) != 0 && url.rfind("http://", 0) != 0)
    throw InputError("--base-url", 0, "must start with https:// or http://");
  for (const char c : url)
    if (c <= ' ' || c == '"' || c == '<' || c == '>' || c == '\\' || c == '#' || c == 0x7f)
      throw InputError("--base-url", 0, "holds a space, quote, '#', angle bracket or control byte");
}

}  // namespace

void AddLinksCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "links", "Write signed participant links for `serve` ([online] require_signed_links)");
  struct Args {
    std::string protocol, study, out, base_url = "http://127.0.0.1:8080/";
    int count = 0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--protocol", a->protocol, "Protocol TOML")->required();
  cmd->add_option("--study", a->study, "Study folder (its web_secret signs the links)")->required();
  cmd->add_option("--count", a->count, "How many links")->required()->check(CLI::Range(1, 100000));
  cmd->add_option("--base-url", a->base_url, "The page's public address")->capture_default_str();
  cmd->add_option("--out", a->out, "CSV of participant,link (default: <study>/links.csv)");
  cmd->callback([a] {
    const protocol::Protocol p = protocol::ReadProtocol(a->protocol);
    CheckBaseUrl(a->base_url);
    store::PrepareWritableStudy(a->study);
    const std::string secret = web::StudySecret(a->study);
    const fs::path out = a->out.empty() ? fs::path(a->study) / "links.csv" : fs::path(a->out);
    std::set<std::string> ids;
    std::vector<std::vector<std::string>> rows{{"participant", "link"}};
    while (static_cast<int>(ids.size()) < a->count) {
      const std::string id = "p" + web::RandomHex(6);  // 48 random bits
      if (ids.insert(id).second)
        rows.push_back({id, Link(a->base_url, id, web::SignLink(secret, id))});
    }
    const std::string csv = FormatCsv(rows);
    const mode_t old = ::umask(077);  // the links admit participants: their owner's alone
    try {
      WriteFileAtomically(out, csv);
    } catch (...) {
      ::umask(old);
      throw;
    }
    ::umask(old);
    std::printf("wrote %d signed links to %s\n", a->count, out.c_str());
    if (!p.online.require_signed_links)
      std::fprintf(stderr,
                   "facestudy: warning: %s: [online] require_signed_links is not set: serve "
                   "accepts unsigned ids too\n",
                   a->protocol.c_str());
  });
}

}  // namespace facestudy::cli
