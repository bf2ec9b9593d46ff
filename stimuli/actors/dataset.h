#pragma once
// The built-in data set: both virtual actors written in the formats a lab's own data
// comes in, plus the ground truth to measure retargeting against.
//
//   DIR/scan/            OBJ folder: neutral.obj, one AUxx[L|R].obj per shape, texture.png
//   DIR/mocap/basis/     one C3D per single-AU recording, named by label (AU01.c3d ...)
//   DIR/mocap/takes/     one C3D per complex expression (happy.c3d ...)
//   DIR/ground_truth.json  per recording: AU time courses, head pose per frame, dropouts
//   DIR/README.md        what the folder holds

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace facestudy::actors {

struct ActorDatasetOptions {
  uint64_t seed = 1;
  bool quiet = false;  // no progress output
};

struct ActorDatasetSummary {
  int scan_vertices = 0, scan_triangles = 0, scan_shapes = 0;
  int markers = 0;
  int basis_recordings = 0, expression_recordings = 0;
  long frames = 0;           // over all recordings
  long dropped_samples = 0;  // marker samples removed as dropouts
  double seconds = 0.0;      // wall time
  // Several lines for the terminal.
  std::string BriefReport() const;
};

// Writes the data set to `dir` (replacing an earlier one; nothing is left half-written).
// Throws InputError when `dir` cannot be written.
ActorDatasetSummary WriteActorDataset(const std::filesystem::path& dir,
                                      const ActorDatasetOptions& options);

}  // namespace facestudy::actors
