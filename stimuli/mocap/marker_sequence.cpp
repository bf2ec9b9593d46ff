#include "stimuli/mocap/marker_sequence.h"

namespace facestudy::mocap {

std::vector<Gap> FindGaps(const MarkerSequence& seq) {
  std::vector<Gap> gaps;
  for (int m = 0; m < seq.markers(); ++m) {
    int start = -1;
    for (int f = 0; f <= seq.frames(); ++f) {
      const bool miss = f < seq.frames() && seq.missing(f, m);
      if (miss && start < 0) start = f;
      if (!miss && start >= 0) {
        gaps.push_back({m, start, f - start});
        start = -1;
      }
    }
  }
  return gaps;
}

long CountMissing(const MarkerSequence& seq) {
  long n = 0;
  for (int f = 0; f < seq.frames(); ++f)
    for (int m = 0; m < seq.markers(); ++m) n += seq.missing(f, m);
  return n;
}

}  // namespace facestudy::mocap
