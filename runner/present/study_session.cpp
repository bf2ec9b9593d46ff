#include "runner/present/study_session.h"

#include <optional>
#include <system_error>

#include "facestudy/common/input_error.h"
#include "runner/session/admission.h"
#include "runner/session/stored_session.h"
#include "runner/store/opened_study.h"
#include "runner/store/record_study.h"
#include "runner/store/study_store.h"

namespace facestudy::present {

namespace fs = std::filesystem;

namespace {

// What is checked before the window opens, reading the study only (when it holds one):
// the study's protocol, and the participant's earlier sessions.
void CheckStudyBeforeWindow(const protocol::Protocol& p, const fs::path& study,
                            const SessionOptions& o) {
  const fs::path db = study / "study.sqlite";
  std::error_code ec;
  if (!fs::is_regular_file(db, ec) || fs::file_size(db, ec) == 0) return;  // nothing stored yet
  const store::StudyStore s(study, store::Access::kRead);
  store::CheckStudyProtocol(s, p);
  session::ParticipantRecord record = session::StoredParticipant(s, o.participant);
  record.study = study.string();  // as the caller named it
  const session::AdmissionDecision d = session::Admit(record, {o.resume, o.allow_finished});
  if (!d.admitted()) throw InputError(o.participant, 0, d.message);
}

}  // namespace

SessionSummary RunStudySession(const protocol::Protocol& p, const fs::path& study,
                               const SessionOptions& o) {
  CheckStudyBeforeWindow(p, study, o);
  std::optional<store::OpenedStudy> opened;  // once the display and its timing have passed
  return RunSession(
      p,
      [&]() -> store::StudyStore& {
        opened.emplace(study, /*keep_answers=*/true);  // a person's answers stay
        store::RecordStudy(opened->store(), p);
        return opened->store();
      },
      o);
}

}  // namespace facestudy::present
