// facestudy links: participant links that cannot be guessed, for a protocol whose
// [online] require_signed_links is set (runner/web/signed_links.h).
#include <cstdio>
#include <memory>
#include <string>

#include "cmd/commands.h"
#include "runner/web/signed_links.h"

namespace facestudy::cli {

void AddLinksCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "links", "Write signed participant links for `serve` ([online] require_signed_links)");
  auto o = std::make_shared<web::SignedLinksOptions>();
  cmd->add_option("--protocol", o->protocol, "Protocol TOML")->required();
  cmd->add_option("--study", o->study, "Study folder (its web_secret signs the links)")->required();
  cmd->add_option("--count", o->count, "How many links")
      ->required()
      ->check(CLI::Range(1, web::kMaxSignedLinks));
  cmd->add_option("--base-url", o->base_url, "The page's public address")->capture_default_str();
  cmd->add_option("--out", o->out, "CSV of participant,link (default: <study>/links.csv)");
  cmd->callback([o] {
    const web::SignedLinksSummary s = web::WriteSignedLinks(*o);
    std::printf("%s\n", s.BriefReport().c_str());
    for (const std::string& w : s.warnings)
      std::fprintf(stderr, "facestudy: warning: %s\n", w.c_str());
  });
}

}  // namespace facestudy::cli
