#pragma once
// The marker basis (the paper's morphable model of motion-capture markers): per AU, the
// aligned peak frame minus the aligned neutral start of that AU's single recording.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "stimuli/solve/take_alignment.h"

namespace facestudy::solve {

struct MarkerBasis {
  std::vector<std::string> aus;      // K canonical AU labels ("AU01"), sorted
  std::vector<std::string> markers;  // M face-marker labels, row order of B
  // 3M x K, mm per unit weight, reference head frame: rows 3m..3m+2 are marker m.
  Eigen::MatrixXd B;
  std::vector<int> peak_frames;              // per AU, in its recording
  std::vector<int> plateau_frames;           // per AU, frames averaged for the peak
  std::vector<double> peak_displacement_mm;  // mean marker displacement at the peak
  HeadReference reference;                   // every take is aligned to this
  std::vector<std::string> warnings;         // e.g. nearly collinear AUs

  int size() const { return static_cast<int>(aus.size()); }
};

struct BasisOptions {
  AlignmentOptions alignment;
  // AU labels to keep (any spelling); empty keeps every recording in the folder.
  std::vector<std::string> aus;
  // The aligned peak is the mean of the apex plateau around the peak frame: the
  // contiguous frames whose mean displacement rose at least (1 - plateau) as far as the peak,
  // at most plateau_half_width_s either side. A single noisy frame would put its noise
  // (0.2 mm per coordinate on every marker) into the basis for good; 0 half width
  // takes the peak frame alone, as the paper describes.
  double plateau = 0.15;
  double plateau_half_width_s = 0.1;
  // Pairs of basis columns whose |cosine| exceeds this are reported as nearly collinear.
  double collinear_cosine = 0.95;
};

// The AU recordings of a folder: files named by AU label with a marker extension
// (AU01.c3d, AU12.trc, au4.csv), as (canonical label, path), sorted by label.
std::vector<std::pair<std::string, std::filesystem::path>> ListAuRecordings(
    const std::filesystem::path& dir);

// Builds the basis from the single-AU recordings in `dir`. The reference head frame is
// the neutral start of the first recording (by label). Throws InputError for a folder
// without AU recordings, an AU of `aus` without a recording, recordings whose markers
// differ (naming them), and alignment problems.
MarkerBasis BuildMarkerBasis(const std::filesystem::path& dir, const BasisOptions& options);

// Checks that `take` has exactly the basis markers; throws InputError(take.file) naming
// the missing and the extra ones.
void CheckSameMarkers(const MarkerBasis& basis, const AlignedTake& take);

// Labels present in both lists, canonical (model::CanonicalAuLabel) and sorted: the
// paper's common basis of the scan model's shapes and the mocap actor's recordings.
std::vector<std::string> CommonBasis(const std::vector<std::string>& scan,
                                     const std::vector<std::string>& mocap);

}  // namespace facestudy::solve
