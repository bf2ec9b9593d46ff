#pragma once
// The virtual mocap actor: another person of the ICT-FaceKit head than the scan actor
// (ict_head.h), 69 skin markers on vertices of its face and 3
// markers on a rigid head target, recorded at 120 Hz in a lab frame with z up. It
// performs 20 basic facial actions (one recording each: neutral, onset, peak, offset,
// neutral) and the paper's 12 complex expressions, with rigid head motion, spontaneous
// blinks, 0.2 mm marker noise, dropouts up to 0.3 s, a different head pose at the start
// of every recording, and combination effects (skin saturation, actions outside the
// basis), so a complex expression is not an exact sum of single-AU peaks.

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "facestudy/common/random.h"
#include "stimuli/mocap/marker_sequence.h"

namespace facestudy::actors {

inline constexpr double kMocapRateHz = 120.0;
inline constexpr double kMarkerNoiseMm = 0.2;  // sd per coordinate, 2 mm face markers
// The head target carries larger markers (10 mm), which the cameras locate better.
inline constexpr double kHeadMarkerNoiseMm = 0.1;
inline constexpr int kFaceMarkers = 69, kHeadMarkers = 3;

struct MarkerSite {
  std::string label;
  int vertex = -1;            // the skin vertex it sits on (face markers)
  bool head_target = false;   // on the rigid head target
  Eigen::Vector3d target_mm;  // head-frame position (head-target markers)
};

struct MocapActor {
  std::vector<double> identity;   // coefficients on ICT's identity components
  std::vector<MarkerSite> sites;  // 69 face markers, then the 3 head-target markers
  // 3 x 72 neutral marker positions in the head frame (mm; x right, y up, z forward):
  // the skin vertex, 1 mm out along its normal (2 mm spheres).
  Eigen::Matrix3Xd neutral;
  // The actor's own amplitude of each action relative to the catalogue (identity).
  std::map<std::string, double> gain;
  // Intensity of the apex in this actor's single-AU recording of each action.
  std::map<std::string, double> recorded_peak;
  // Marker displacement (3 x 72, head frame, mm) of action `label` at intensity 1: its
  // FACS-table shapes at the marker vertices, times the actor's gain. Zero for a label
  // neither table has.
  Eigen::Matrix3Xd Delta(const std::string& label) const;
};

// The 20 actions of the mocap actor's basis recordings: the 17 shared with the scan actor
// (1, 2, 4, 5, 6, 7, 9, 10, 12, 14, 15, 17, 20, 23, 25, 26, 45), the paper's common
// basis, and 11, 38, 41, which the scan model lacks (MocapOnlyActions()).
std::vector<std::string> MocapActorLabels();

// The mocap actor's identity coefficients (on ICT's identity components 0-7).
const std::vector<double>& MocapIdentity();

MocapActor MakeMocapActor(uint64_t seed);

// One timed activation of an action: 0 before onset, smooth rise to `amplitude` over
// rise_s, held for hold_s, smooth fall over fall_s.
struct AuEvent {
  std::string au;
  double onset_s, rise_s, hold_s, fall_s, amplitude;
  double At(double time_s) const;
};

// Rigid head motion of a script: rotations in degrees about the head pivot, translation
// in mm (head frame); `frequency_hz` only for the oscillating kinds.
struct HeadEvent {
  enum class Kind { kNod, kShake, kTilt, kTurn, kPitch, kWithdraw };
  Kind kind;
  double start_s, duration_s, amplitude, frequency_hz = 0.0;
};

struct ExpressionScript {
  std::string name;       // "Agreement Continue"
  std::string file_stem;  // "agreement_continue"
  double duration_s;
  std::string recipe;  // where the AU course comes from (EMFACS prototype / recipe)
  std::vector<AuEvent> aus;
  std::vector<HeadEvent> head;
};

// The paper's 12 complex expressions (its Table 1).
std::vector<ExpressionScript> ComplexExpressions();

// A performed recording with its ground truth.
struct Recording {
  std::string name;       // "AU12" or "Happy"
  std::string file_stem;  // "AU12" or "happy"
  bool single_au = false;
  mocap::MarkerSequence markers;  // lab frame, mm, noise and dropouts applied
  // Per action, per frame: intensity on the scale of the actor's own single-AU peak
  // (1 = as strong as in that action's single-AU recording).
  std::map<std::string, std::vector<double>> weights;
  // Actions outside the actor's 25 (AU16, AU24 ...): raw intensity per frame.
  std::map<std::string, std::vector<double>> unmodelled;
  // Head frame -> lab frame, per frame (lab = R * head + t, mm).
  std::vector<Eigen::Isometry3d> head_to_lab;
  std::vector<mocap::Gap> dropped;  // samples removed as dropouts
};

// A single-AU recording of `label` (2.2 s: neutral, onset, apex, offset, neutral).
Recording PerformSingleAu(const MocapActor& actor, const std::string& label, Random& rng);

// A complex expression after `script`, with spontaneous blinks.
Recording PerformExpression(const MocapActor& actor, const ExpressionScript& script, Random& rng);

}  // namespace facestudy::actors
