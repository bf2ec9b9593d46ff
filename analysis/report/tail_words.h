#pragma once
// A test's tails in a report's words: "two-tailed" or "one-tailed".

#include "analysis/stats/tests.h"

namespace facestudy::report {

inline const char* TailedWord(stats::Tail tail) {
  return tail == stats::Tail::kTwo ? "two-tailed" : "one-tailed";
}

}  // namespace facestudy::report
