#pragma once
// ground_truth.json of the built-in actors: what `facestudy actors` writes and
// `solve --evaluate`, `stimuli` (expression names) and the tests read. The one reader
// and writer of the format.
//
// Units: rate in Hz, noise in mm (sd per coordinate), AU courses on the scale of the
// actor's own single-AU peaks (1 = as strong as in that AU's single recording), head
// pose per 120 Hz frame as head frame -> lab frame (rotation vector in rad, translation
// in mm), gaze in the head in degrees. Frames are 0-based.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace facestudy::formats {

// A marker's dropout: samples first_frame .. first_frame + frames - 1 are missing.
struct Dropout {
  std::string marker;
  int first_frame = 0, frames = 0;
};

struct GroundTruthRecording {
  std::string name;
  std::string file;        // relative to the data set's folder
  bool single_au = false;  // "kind": "single_au" or "complex"
  int frames = 0;          // F, at rate_hz
  double duration_s = 0;
  std::string recipe;                                     // complex expressions only, may be empty
  std::map<std::string, std::vector<double>> weights;     // AU label -> F values
  std::map<std::string, std::vector<double>> unmodelled;  // actions outside the basis
  std::vector<std::array<double, 3>> head_rotation_vector_rad;  // F
  std::vector<std::array<double, 3>> head_translation_mm;       // F
  // F (complex expressions; empty for single-AU recordings): where the eyes look in the
  // head, degrees, left yaw, left pitch, right yaw, right pitch; yaw > 0 toward the
  // actor's left, pitch > 0 up (stimuli/actors/gaze_script.h).
  std::vector<std::array<double, 4>> gaze_in_head_deg;
  std::vector<Dropout> dropped;
};

struct GroundTruth {
  std::string generator;
  uint64_t seed = 1;
  double rate_hz = 120, marker_noise_mm = 0, head_marker_noise_mm = 0;
  std::map<std::string, std::string> au_names;  // label -> FACS name
  // The scan actor.
  std::string scan_folder = "scan";
  int scan_vertices = 0, scan_triangles = 0;
  std::vector<std::string> scan_shapes;
  // The mocap actor.
  std::vector<std::string> face_markers, head_markers, actions;
  std::map<std::string, double> recorded_peak_intensity, gain;
  std::vector<GroundTruthRecording> recordings;
};

// Throws InputError(path, 0, ..., key path) for a missing file, invalid JSON, a missing
// key or one of the wrong type, a kind other than single_au/complex, or per-frame arrays
// whose length is not the recording's frame count.
GroundTruth ReadGroundTruth(const std::filesystem::path& path);

// Writes `gt` atomically (1-space indented JSON, keys sorted, '\n' at the end).
void WriteGroundTruth(const GroundTruth& gt, const std::filesystem::path& path);

}  // namespace facestudy::formats
