#include "stimuli/solve/take_file.h"

#include "stimuli/mocap/marker_file.h"

namespace facestudy::solve {

TakeFileSolution SolveTakeFile(const MarkerBasis& basis, const std::filesystem::path& path,
                               const TakeFileOptions& options) {
  TakeFileSolution s;
  const mocap::MarkerSequence seq = mocap::ReadMarkerFile(path);
  s.take = AlignTake(seq, path.string(), basis.reference, options.alignment);
  CheckSameMarkers(basis, s.take);
  for (const auto& e : s.take.gaps.left)
    s.warnings.push_back("marker " + e.label + " frames " + std::to_string(e.gap.first) + "-" +
                         std::to_string(e.gap.first + e.gap.length - 1) + " left missing (" +
                         e.reason + ")");
  s.solved = SolveTake(basis, s.take, options.decompose);
  if (options.unfiltered_a) {  // the same markers without the low-pass
    AlignmentOptions raw = options.alignment;
    raw.lowpass.cutoff_hz = 0;
    s.a_raw = Decompose(basis.B, basis.aus, AlignTake(seq, path.string(), basis.reference, raw),
                        options.decompose);
  }
  return s;
}

}  // namespace facestudy::solve
