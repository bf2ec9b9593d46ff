// facestudy links: participant links that cannot be guessed, for a protocol whose
// [online] require_signed_links is set (runner/web/signed_links.h).
#include <cstdio>
#include <memory>
#include <string>

#include "cmd/commands.h"
#include "facestudy/common/input_error.h"
#include "runner/web/prolific_links.h"
#include "runner/web/signed_links.h"

namespace facestudy::cli {

void AddLinksCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "links",
      "Write signed participant links for `serve` ([online] require_signed_links), or with "
      "--prolific the links to paste into Prolific");
  auto o = std::make_shared<web::SignedLinksOptions>();
  cmd->add_option("--protocol", o->protocol, "Protocol TOML")->required();
  cmd->add_option("--study", o->study, "Study folder (its web_secret signs the links)");
  auto prolific = std::make_shared<bool>(false);
  cmd->add_flag("--prolific", *prolific,
                "Print the study URL and completion codes to paste into Prolific instead");
  cmd->add_option("--count", o->count, "How many links (without --prolific)")
      ->check(CLI::Range(1, web::kMaxSignedLinks));
  cmd->add_option("--base-url", o->base_url, "The page's public address")->capture_default_str();
  cmd->add_option("--out", o->out, "CSV of participant,link (default: <study>/links.csv)");
  cmd->callback([o, prolific] {
    if (*prolific) {
      const web::ProlificLinks l = web::MakeProlificLinks(o->protocol, o->base_url);
      for (const std::string& line : l.Lines()) std::printf("%s\n", line.c_str());
      for (const std::string& w : l.warnings)
        std::fprintf(stderr, "facestudy: warning: %s\n", w.c_str());
      return;
    }
    if (o->study.empty() || o->count == 0)
      throw InputError("links", 0, "--study and --count are needed (or --prolific)");
    const web::SignedLinksSummary s = web::WriteSignedLinks(*o);
    std::printf("%s\n", s.BriefReport().c_str());
    for (const std::string& w : s.warnings)
      std::fprintf(stderr, "facestudy: warning: %s\n", w.c_str());
  });
}

}  // namespace facestudy::cli
