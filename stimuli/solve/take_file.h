#pragma once
// A marker take file (.c3d, .trc, marker .csv) solved on a marker basis, the one
// definition of what `solve` and the stimulus set do with one: read it, gap-fill, align it
// to the basis's reference head frame, check it has the basis's markers, and decompose it
// with both of the paper's techniques (solve_take.h); what was odd comes back as warnings,
// never printed.
//
// Not handled here: blendshape captures (stimuli/capture/capture_file.h).

#include <filesystem>
#include <string>
#include <vector>

#include "stimuli/solve/decompose.h"
#include "stimuli/solve/marker_basis.h"
#include "stimuli/solve/solve_take.h"
#include "stimuli/solve/take_alignment.h"

namespace facestudy::solve {

struct TakeFileOptions {
  AlignmentOptions alignment;  // markers, gap filling and low-pass of the take
  DecomposeOptions decompose;
  bool unfiltered_a = false;  // also technique A of the take aligned without the low-pass
};

struct TakeFileSolution {
  // The take, 3M x F in the basis's reference head frame (mm), with its head pose per
  // frame (reference head frame -> lab frame).
  AlignedTake take;
  TakeSolution solved;  // A (K x F) and B
  Decomposition a_raw;  // K x F, with unfiltered_a only: A without the low-pass
  // One line each, without the file name: "marker X frames 3-9 left missing (reason)".
  std::vector<std::string> warnings;
};

// Solves the marker take at `path` on `basis` (3M x K, mm). Throws InputError(path) for a
// file that cannot be read, an unknown extension, markers the basis has and the take has
// not, or an alignment that fails (AlignTake, CheckSameMarkers).
TakeFileSolution SolveTakeFile(const MarkerBasis& basis, const std::filesystem::path& path,
                               const TakeFileOptions& options = {});

}  // namespace facestudy::solve
