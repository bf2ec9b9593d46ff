#pragma once
// Gap filling: missing samples inside a marker trajectory are filled by a natural cubic
// spline through the valid samples around the gap (up to 12 on each side). Gaps longer
// than a limit, and gaps touching the start or the end of the take, are reported and
// left missing, never invented.

#include <string>
#include <vector>

#include "stimuli/mocap/marker_sequence.h"

namespace facestudy::mocap {

struct GapFillOptions {
  double max_gap_s = 0.5;  // seconds, 0 to kMaxGapS; longer gaps are left missing
  static constexpr double kMaxGapS = 3600;
  // False, with `error` naming the field, for a max_gap_s that is negative, not finite
  // or over kMaxGapS.
  bool IsValid(std::string* error) const;
};

struct GapFillReport {
  struct Entry {
    Gap gap;
    std::string label;   // of the marker
    std::string reason;  // empty for a filled gap; else why it was left missing
  };
  std::vector<Entry> filled, left;
  long filled_samples() const;
  long left_samples() const;
  // One line: "filled 4 gaps (106 samples), left 0".
  std::string BriefReport() const;
};

// Fills the gaps of `seq` in place (positions in mm) and says what it did. `options` must
// be valid (IsValid); std::invalid_argument otherwise.
GapFillReport FillGaps(MarkerSequence& seq, const GapFillOptions& options = {});

}  // namespace facestudy::mocap
