// facestudy approvals: the Prolific submissions to approve, and those to review first.
#include <cstdio>
#include <memory>

#include "cmd/commands.h"
#include "runner/web/approvals.h"

namespace facestudy::cli {

void AddApprovalsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "approvals", "Write the Prolific ids to approve (finished, not excluded) and to review");
  auto o = std::make_shared<web::ApprovalsOptions>();
  cmd->add_option("--study", o->study, "Study folder served with `serve`")->required();
  cmd->add_option("--protocol", o->protocol,
                  "Protocol whose [exclusion] rules apply (default: the recorded one)");
  cmd->add_option("--out", o->out, "Folder for approve.csv and review.csv (default: the study)");
  cmd->callback([o] {
    const web::ApprovalsSummary s = web::WriteApprovals(*o);
    std::printf("%s\n", s.BriefReport().c_str());
  });
}

}  // namespace facestudy::cli
