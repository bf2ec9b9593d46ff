#pragma once
// manifest.json of a stimulus set: what `facestudy stimuli` writes and the runner, the
// simulator, the export and the analysis read. The one reader and writer of the format.
//
// Layout, schema 2 (keys in alphabetical order, as written):
//   { "basis": [AU labels], "codec": "h264", "conditions": ["A", "B"],
//     "expressions": [ {...}, ... ], "fps": 30, "generator": "...", "height": 640,
//     "lighting": "...", "motion_blur_subframes": 4, "pixel_format": "yuv420p",
//     "renderer": "...", "schema": 2, "width": 480 }
// `conditions` are the set's techniques (labels, in the order designs list them; "A" and
// "B" for a set that `facestudy stimuli` rendered). Each expression (an item): name,
// movies {condition: path} with every condition of the set (paths relative to the
// manifest's folder), and optionally reference (the item's reference clip, e.g. video of
// the captured actor), sha256 {condition or "reference": 64 hex digits of the file},
// covariates {name: number} (of the item) and condition_covariates {name: {condition:
// number}} (of the item and condition). From `facestudy stimuli` also: duration_s (s),
// frames (movie frames), head_speed_mm_s (mm/s), mesh_difference_mm (mm, technique A
// against B), residual_mm_rms {technique: mm}, face_coverage_start {technique: fraction of
// the first frame}, face_touches_frame_border, peak_frame_120hz, take, gltf {technique:
// path}, weights {technique: path, head_pose: path} (relative paths; one entry per
// technique rendered: A, B and A-raw), and for a take from a blendshape capture capture
// {format, mapping}. Catch trials add frozen {condition: path}: the condition's movie
// frozen on its first frame (stimuli/stimulus_set/catch_movies.h), its digest in sha256
// under "frozen:<condition>" (FrozenDigestKey); written only when there is one; "offset"
// catch trials add offset {condition: path} the same way ("offset:<condition>"), MUSHRA
// designs anchors {kind: path} ("anchor:<kind>"). A movie
// with sound adds audio {condition or "reference": {codec, rate_hz, channels, duration_s,
// start_s, loudness_lufs}} (ManifestAudio); written only for a set with sound.
//
// Schema 1 (no "schema" key) is read as schema 2 with conditions A and B.
//
// Reading: `name` and `movies` are required (a lab's hand-made manifest may hold no
// more); every other key may be absent (read as NaN, -1 or empty), but a key that is
// present must have its type. Errors name the file and the key path.

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace facestudy::formats {

// A movie's sound as the manifest records it (media/audio_track.h measures it).
struct ManifestAudio {
  std::string codec;  // e.g. "aac"
  int rate_hz = 0, channels = 0;
  double duration_s = std::nan("");  // of the sound, s
  double start_s = std::nan("");     // its first sample relative to video frame 0, s
  // Integrated loudness (EBU R128, LUFS); NaN for a sound too short or silent to measure.
  double loudness_lufs = std::nan("");
};

struct ManifestExpression {
  std::string name;
  std::map<std::string, std::string> movies;  // condition -> path relative to the manifest
  std::string reference;                      // the reference clip's path; empty: none
  std::map<std::string, std::string> sha256;  // condition, "reference", "frozen:<c>" -> hex
  std::map<std::string, double> covariates;   // of the item
  std::map<std::string, std::map<std::string, double>> condition_covariates;  // name -> cond
  // condition -> its movie frozen on the first frame (a catch trial's still clip), a path
  // relative to the manifest; its digest in sha256 under FrozenDigestKey. Empty: none made.
  std::map<std::string, std::string> frozen;
  // condition -> its movie whose pictures lag its sound (an "offset" catch trial's clip,
  // stimuli/stimulus_set/catch_movies.h), relative to the manifest; its digest in sha256
  // under OffsetDigestKey. Empty: none made.
  std::map<std::string, std::string> offset;
  // anchor kind -> a MUSHRA anchor made from the item's reference condition's movie
  // (stimuli/stimulus_set/anchor_movies.h), relative to the manifest; its digest in sha256
  // under AnchorDigestKey. Empty: none made.
  std::map<std::string, std::string> anchors;
  // condition or kReferenceKey -> its movie's sound; a movie without sound has no entry.
  std::map<std::string, ManifestAudio> audio;
  std::string take;  // the mocap take, relative to the takes folder
  // A take from a blendshape capture: its format ("openface", "live-link-face",
  // "blendshape-csv", "mediapipe-csv", "audio2face-json") and how its channels became
  // AUs; both empty for marker takes.
  std::string capture_format, capture_mapping;
  // Per technique ("A", "B", "A-raw"): relative paths; empty maps when absent.
  std::map<std::string, std::string> gltf, weights;
  std::string head_pose;  // relative path, may be empty
  int frames = -1;        // movie frames, -1 unknown
  double duration_s = std::nan(""), head_speed_mm_s = std::nan(""),
         mesh_difference_mm = std::nan("");
  // Per technique: rms marker residual (mm, >= 0) and face share of the first frame.
  std::map<std::string, double> residual_mm_rms, face_coverage_start;
  bool touches_border = false;
  int peak_frame_120hz = -1;

  // The movie of `condition` (which the item must have: the reader checks every one).
  const std::string& Movie(const std::string& condition) const { return movies.at(condition); }
};

// The key of a reference clip's digest in ManifestExpression::sha256.
inline constexpr const char* kReferenceKey = "reference";

// The key of condition `condition`'s frozen movie's digest in ManifestExpression::sha256:
// "frozen:<condition>".
inline std::string FrozenDigestKey(const std::string& condition) {
  return "frozen:" + condition;
}
// The same for its offset movie: "offset:<condition>".
inline std::string OffsetDigestKey(const std::string& condition) {
  return "offset:" + condition;
}
// The same for its MUSHRA anchor of kind `kind`: "anchor:<kind>".
inline std::string AnchorDigestKey(const std::string& kind) {
  return "anchor:" + kind;
}

struct StimulusManifest {
  int schema = 2;  // as read (1: an older manifest); always written as 2
  std::vector<std::string> conditions = {"A", "B"};
  std::string generator, codec = "h264", pixel_format = "yuv420p", renderer, lighting;
  // The eyes drawn: "none" (the paper's), "static" (looking at the camera), "tracked" (the
  // takes' gaze); empty for a set of a lab's own movies (not written then).
  std::string eyes;
  int fps = 30, width = 0, height = 0, motion_blur_subframes = 1;
  std::vector<std::string> basis;  // the AU labels of technique A
  std::vector<ManifestExpression> expressions;

  // The expression called `name`, or nullptr.
  const ManifestExpression* Find(const std::string& name) const;
};

// Throws InputError(path, 0, ..., key path) for a missing file, invalid JSON, a missing
// name or movie, a movie of a condition the set does not list, fewer than two
// conditions or one listed twice, a value of the wrong type, a negative duration, speed
// or distance, two expressions of one name, a frozen movie of a condition the set does
// not list, or a digest of no movie of the item.
StimulusManifest ReadStimulusManifest(const std::filesystem::path& path);

// Every field of `m` but the expressions, as one text (compact JSON, as written): equal
// for two sets rendered with the same generator, renderer, size, rate, conditions, basis
// and eyes. What `facestudy stimuli merge` compares its shards by.
std::string StimulusSettingsText(const StimulusManifest& m);

// The item the paper's Figure 5 shows (its morph weights, technique A above B): of the
// expressions with weights of both A and B (non-empty paths), the one whose head moves
// least (the lowest head_speed_mm_s), so that its weights show the face's own motion with
// the least head motion beside it; an item of unknown speed (NaN) comes after every known
// one, and a tie goes to the first in the manifest's order. Empty when no expression has
// weights of both. On the built-in stimulus set that is Happy (a 3 degree pitch over 3 s;
// every other take turns, nods, shakes or withdraws its head more). The one definition of
// the rule: the analysis's Figure 5 and the stimulus set's pictures/figure5_<item>.png.
std::string Figure5Item(const StimulusManifest& manifest);

// Writes `m` to `path` atomically (2-space indented JSON, keys sorted, '\n' at the end).
void WriteStimulusManifest(const StimulusManifest& m, const std::filesystem::path& path);

}  // namespace facestudy::formats
