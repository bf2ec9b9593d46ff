#pragma once
// What a study was run with, kept in its store by every writer (run, simulate, serve).

#include "runner/protocol/protocol.h"
#include "runner/store/study_store.h"

namespace facestudy::store {

// Records the protocol's study name, its stimulus set and protocol file (absolute paths)
// and the schedules' seed. A study holds one protocol: another name or seed is refused
// with InputError(store path).
void RecordStudy(StudyStore& store, const protocol::Protocol& p);

}  // namespace facestudy::store
