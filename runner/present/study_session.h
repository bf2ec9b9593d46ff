#pragma once
// A participant's session in the window, into a study folder (`facestudy run`): the
// study is read before the window opens and written only once the display and its
// timing have passed, so a refused session leaves a study as it was (a new one not made
// at all). The session itself is presenter.h's RunSession.

#include <filesystem>

#include "runner/present/presenter.h"
#include "runner/protocol/protocol.h"

namespace facestudy::present {

// Runs options.participant's session of `protocol` (pairs resolved) into
// `study`/study.sqlite. First, reading only (and only when the study holds a non-empty
// study.sqlite): store::CheckStudyProtocol, and session::Admit with options.resume and
// options.allow_finished (InputError(participant) naming `resume` or `allow_finished`
// when refused). Then RunSession, which opens the study for writing (store::OpenedStudy
// keeping answers: a person's answered trials stay whatever follows) and records the
// protocol (store::RecordStudy) once the display and timing have passed. Returns its
// summary; throws what it throws.
SessionSummary RunStudySession(const protocol::Protocol& protocol,
                               const std::filesystem::path& study, const SessionOptions& options);

}  // namespace facestudy::present
