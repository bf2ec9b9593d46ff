#pragma once
// What a study was run with, kept in its store by every writer (run, simulate, serve).

#include "runner/protocol/protocol.h"
#include "runner/store/study_store.h"

namespace facestudy::store {

// Checks, writing nothing, that the store may take the protocol's participants: a study
// holds one protocol, and another study name or seed is refused with InputError(store
// path). A store opened for reading will do.
void CheckStudyProtocol(const StudyStore& store, const protocol::Protocol& p);

// CheckStudyProtocol, then records the protocol's study name, its stimulus set and
// protocol file (absolute paths) and the schedules' seed.
void RecordStudy(StudyStore& store, const protocol::Protocol& p);

}  // namespace facestudy::store
