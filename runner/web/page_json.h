#pragma once
// What the participant's page is sent of a study (WebStudy's replies): the protocol as the
// page needs it, and the steps of a session.

#include <nlohmann/json_fwd.hpp>

#include "runner/protocol/protocol.h"
#include "runner/session/session.h"

namespace facestudy::web {

// What the page needs of the protocol: keys, rates, colours, questionnaire, the design's
// kind, layout, trial question (the first question's prompt) and questions [{id, prompt,
// scale (a rating design's: kind, lowest, points, labels, min, max)}] in the order they
// are asked, play_through, [online], and for a protocol whose trials play sound audio
// {play, volume_db, headphone_check} (absent otherwise: the page plays none); the texts
// come with the steps.
nlohmann::json ProtocolJson(const protocol::Protocol& p);

// What a step is on the page: {kind, text, trial}; for a break {..., then}, the step after
// it; for a trial {..., pause}, its pause, which names the step Escape again goes to
// {..., stop}: the page makes up no step.
nlohmann::json StepJson(const session::Step& s);

}  // namespace facestudy::web
